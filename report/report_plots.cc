#include "report/report_plots.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/error.h"

namespace softbench::report {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
// One colour per finger, the same in every plot.
const char* const kFingerColors[3] = {"#1f77b4", "#d62728", "#2ca02c"};

std::string FingerName(int f) { return "F" + std::to_string(f + 1); }

}  // namespace

std::vector<FingerEvents> FingerEventsOf(const std::vector<dataset::StateSample>& state) {
  std::vector<FingerEvents> events(3);
  for (int f = 0; f < 3; ++f) {
    double start = kNaN;
    for (size_t i = 0; i < state.size(); ++i) {
      const bool touching = state[i].contact_force_N[f] > kContactForce_N;
      if (touching && std::isnan(start)) start = state[i].time_s;
      if (!touching && !std::isnan(start)) {
        events[f].contact_s.push_back({start, state[i].time_s});
        start = kNaN;
      }
      if (i > 0 && state[i].breakaway[f] && !state[i - 1].breakaway[f]) events[f].breakaway_s.push_back(state[i].time_s);
    }
    if (!std::isnan(start)) events[f].contact_s.push_back({start, state.back().time_s});
  }
  return events;
}

Plot FingerSensorPlot(const std::vector<dataset::SensorSample>& sensors, int finger, const FingerEvents* events) {
  Plot plot;
  plot.title = FingerName(finger) + ": encoder p" + std::to_string(finger + 1) + " and strain f" + std::to_string(finger + 1) +
               (events ? " (shaded: contact; dashed: breakaway)" : "");
  plot.x_label = "time (s)";
  plot.y_label = "encoder (counts)";
  plot.y2_label = "strain (counts)";
  PlotSeries encoder{"p" + std::to_string(finger + 1), {}, {}, {}, "lines", kFingerColors[finger]};
  PlotSeries strain{"f" + std::to_string(finger + 1), {}, {}, {}, "lines", "#ff7f0e"};
  strain.second_axis = true;
  for (const auto& s : sensors) {
    encoder.x.push_back(s.time_s);
    encoder.y.push_back(s.finger_counts[finger]);
    strain.x.push_back(s.time_s);
    strain.y.push_back(s.strain_counts[finger]);
  }
  plot.series = {encoder, strain};
  if (events) {
    for (const auto& [from, to] : events->contact_s) plot.bands.push_back({from, to, "#88cc88"});
    for (const double t : events->breakaway_s) plot.markers.push_back({t, "", "#cc0000"});
  }
  if (!sensors.empty() && sensors.front().time_s < sensors.back().time_s) {
    plot.x_min = sensors.front().time_s;
    plot.x_max = sensors.back().time_s;
  }
  return plot;
}

Plot ForceTorquePlot(const std::vector<dataset::StateSample>& state) {
  Plot plot;
  plot.title = "true contact force (solid, left) and distal torque (points, right)";
  plot.x_label = "time (s)";
  plot.y_label = "contact force (N)";
  plot.y2_label = "distal torque (N m)";
  for (int f = 0; f < 3; ++f) {
    PlotSeries force{FingerName(f) + " force", {}, {}, {}, "lines", kFingerColors[f]};
    PlotSeries torque{FingerName(f) + " torque", {}, {}, {}, "points", kFingerColors[f]};
    torque.second_axis = true;
    for (const auto& s : state) {
      force.x.push_back(s.time_s);
      force.y.push_back(s.contact_force_N[f]);
      torque.x.push_back(s.time_s);
      torque.y.push_back(s.distal_torque_Nm[f]);
    }
    plot.series.push_back(force);
    plot.series.push_back(torque);
  }
  return plot;
}

double PolygonArea(const std::vector<dataset::Point2>& polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2;
}

Plot OutlinePlot(const std::vector<std::vector<dataset::Point2>>& contours,
                 const std::vector<std::vector<dataset::LabeledPoint>>& markers, double fps) {
  Plot plot;
  plot.title = "outline change (exact contour area vs frame 0) and hidden rim markers";
  plot.x_label = "time (s)";
  plot.y_label = "area change (%)";
  plot.y2_label = "hidden markers (%)";
  PlotSeries area{"area change", {}, {}, {}, "lines", "#1f77b4"};
  PlotSeries hidden{"hidden markers", {}, {}, {}, "lines", "#d62728"};
  hidden.second_axis = true;
  const double area0 = contours.empty() ? 0 : PolygonArea(contours[0]);
  for (size_t f = 0; f < contours.size(); ++f) {
    const double a = PolygonArea(contours[f]);
    area.x.push_back(f / fps);
    area.y.push_back(area0 > 0 && a > 0 ? 100.0 * (a - area0) / area0 : kNaN);
  }
  for (size_t f = 0; f < markers.size(); ++f) {
    int hidden_count = 0;
    for (const auto& m : markers[f]) hidden_count += m.visible ? 0 : 1;
    hidden.x.push_back(f / fps);
    hidden.y.push_back(markers[f].empty() ? kNaN : 100.0 * hidden_count / markers[f].size());
  }
  plot.series = {area, hidden};
  return plot;
}

Plot EvalErrorPlot(const CsvTable& per_frame, const std::string& source, double fps) {
  Plot plot;
  plot.title = "tracking error per frame (eval --per-frame)";
  plot.x_label = "time (s)";
  plot.y_label = "error (px)";
  const int frame = per_frame.Column("frame", source);
  const std::pair<const char*, const char*> columns[] = {
      {"hausdorff_ng_px", "Hausdorff, NG"},
      {"hausdorff_chan_vese_px", "Hausdorff, Chan-Vese"},
      {"hausdorff_segmentation_px", "Hausdorff, segmentation alone"},
      {"marker_mean_px", "per-marker error, NG"}};
  const char* const colors[] = {"#1f77b4", "#9467bd", "#7f7f7f", "#d62728"};
  for (size_t c = 0; c < 4; ++c) {
    int column = -1;
    for (size_t j = 0; j < per_frame.columns.size(); ++j) {
      if (per_frame.columns[j] == columns[c].first) column = static_cast<int>(j);
    }
    if (column < 0) continue;
    PlotSeries s{columns[c].second, {}, {}, {}, "lines", colors[c]};
    bool measured = false;
    for (const auto& row : per_frame.rows) {
      s.x.push_back(row[frame] / fps);
      s.y.push_back(row[column]);
      measured = measured || !std::isnan(row[column]);
    }
    if (measured) plot.series.push_back(s);
  }
  return plot;
}

Plot TrajectoryPlot(const dataset::Track& track, int width, int height) {
  Plot plot;
  plot.title = "node trajectories (track.csv), one colour per node (Fig. 6)";
  plot.x_label = "x (px)";
  plot.y_label = "y (px)";
  plot.image_coordinates = true;
  plot.x_min = 0, plot.x_max = width, plot.y_min = 0, plot.y_max = height;
  plot.width_px = 800;
  plot.height_px = std::max(64, std::min(4096, 800 * height / std::max(1, width)));
  for (int n = 0; n < track.node_count; ++n) {
    // Hue by node id, so neighbours along the contour have neighbouring colours.
    const double h = 6.0 * n / std::max(1, track.node_count);
    const double x = 1 - std::abs(std::fmod(h, 2.0) - 1);
    double r = 0, g = 0, b = 0;
    switch (static_cast<int>(h) % 6) {
      case 0: r = 1, g = x; break;
      case 1: r = x, g = 1; break;
      case 2: g = 1, b = x; break;
      case 3: g = x, b = 1; break;
      case 4: r = x, b = 1; break;
      default: r = 1, b = x;
    }
    char color[8];
    std::snprintf(color, sizeof color, "#%02x%02x%02x", int(r * 200), int(g * 200), int(b * 200));
    PlotSeries s{"", {}, {}, {}, "lines", color, 1.0};
    for (const auto& frame : track.frames) {
      if (frame.status == dataset::TrackStatus::kLost || n >= static_cast<int>(frame.nodes.size())) {
        s.x.push_back(kNaN);
        s.y.push_back(kNaN);
      } else {
        s.x.push_back(frame.nodes[n].x);
        s.y.push_back(frame.nodes[n].y);
      }
    }
    plot.series.push_back(s);
  }
  if (plot.series.empty()) plot.series.push_back({});  // a track without nodes: empty axes
  return plot;
}

}  // namespace softbench::report
