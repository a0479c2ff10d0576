#include "vision/evaluation_report.h"

#include <algorithm>
#include <cmath>

#include <fmt/printf.h>

#include "common/json_number.h"

namespace softbench::vision {

double MsPerFrame(double seconds, long frames) { return frames > 0 ? 1e3 * seconds / frames : 0.0; }

nlohmann::json TrackerTimesToJson(const TrackerTimes& t) {
  const long later = std::max<long>(1, t.frames - 1);
  const long moved = std::max<long>(1, t.fitted + t.lost - 1);
  const double per_frame = t.motion_s + t.segmentation.threshold_s + t.segmentation.median_s +
                           t.segmentation.edges_s + t.fit_s;
  return {{"first_frame_ms", 1e3 * t.first_frame_s},
          {"color_gng_ms", 1e3 * t.color_gng_s},
          {"contour_gng_ms", 1e3 * t.contour_gng_s},
          {"per_frame_ms", MsPerFrame(per_frame, later)},
          {"per_frame_with_first_ms", MsPerFrame(per_frame + t.first_frame_s, t.frames)},
          {"motion_ms_per_frame", MsPerFrame(t.motion_s, later)},
          {"threshold_ms_per_motion_frame", MsPerFrame(t.segmentation.threshold_s, moved)},
          {"median_ms_per_motion_frame", MsPerFrame(t.segmentation.median_s, moved)},
          {"edges_ms_per_motion_frame", MsPerFrame(t.segmentation.edges_s, moved)},
          {"fit_ms_per_motion_frame", MsPerFrame(t.fit_s, moved)},
          {"frames", t.frames},
          {"fitted", t.fitted},
          {"held", t.held},
          {"lost", t.lost}};
}

namespace {

nlohmann::json MarkersJson(const MarkerScore& m) {
  return {{"pairs", m.pairs},
          {"mean_px", NumberOrNull(m.mean_px)},
          {"displacement_mean_px", NumberOrNull(m.displacement_mean_px)},
          {"window_frames", m.window_frames},
          {"first_window_px", NumberOrNull(m.first_window_px)},
          {"last_window_px", NumberOrNull(m.last_window_px)},
          {"drift_px", NumberOrNull(m.last_window_px - m.first_window_px)}};
}

nlohmann::json GridJson(const MarkerScore& g) {
  return {{"pairs", g.pairs},
          {"mean_px", NumberOrNull(g.mean_px)},
          {"window_frames", g.window_frames},
          {"first_window_px", NumberOrNull(g.first_window_px)},
          {"last_window_px", NumberOrNull(g.last_window_px)}};
}

}  // namespace

nlohmann::json EvaluationToJson(const DatasetEvaluation& ev, const std::string& dataset, const std::string& ng_source) {
  const dataset::DatasetInfo& info = ev.info;
  const cv::Rect& rect = ev.hsv_rect;
  nlohmann::json j;
  j["dataset"] = dataset;
  j["object"] = info.object;
  j["scene"] = info.scene;
  j["frames"] = ev.frames;
  j["width"] = info.width;
  j["height"] = info.height;
  j["segmentation"] = {{"E_proposed", ev.e_proposed},
                       {"E_classical_hsv", ev.e_classical},
                       {"object_color", {{"h", ev.color.h}, {"s", ev.color.s}, {"v", ev.color.v}}},
                       {"classical_color",
                        {{"h", ev.classical_color.h}, {"s", ev.classical_color.s}, {"v", ev.classical_color.v}}},
                       {"hsv_rect", {rect.x, rect.y, rect.width, rect.height}},
                       {"tolerance", {ev.tolerance.h, ev.tolerance.s, ev.tolerance.v}}};
  const TrackingScore& ng = ev.ng;
  nlohmann::json ng_json = {{"source", ng_source},
                            {"nodes", ev.nodes},
                            {"contour_nodes", ev.contour_nodes},
                            {"hausdorff_mean_px", NumberOrNull(ng.Mean())},
                            {"hausdorff_max_px", ng.hausdorff_max},
                            {"hausdorff_mean_normalized", NumberOrNull(ng.MeanNorm())},
                            {"lost_frames", ng.lost},
                            {"order_swap_frames", ng.swap_frames},
                            {"order_swaps", ng.swaps}};
  if (!ev.given_track) ng_json["times"] = TrackerTimesToJson(ev.ng_times);
  j["tracking"]["ng"] = ng_json;
  if (ev.chan_vese) {
    const TrackingScore& cv = *ev.chan_vese;
    j["tracking"]["chan_vese"] = {{"hausdorff_mean_px", NumberOrNull(cv.Mean())},
                                  {"hausdorff_max_px", cv.hausdorff_max},
                                  {"hausdorff_mean_normalized", NumberOrNull(cv.MeanNorm())},
                                  {"lost_frames", cv.lost},
                                  {"times", TrackerTimesToJson(ev.chan_vese_times)}};
    j["tracking"]["fit_time_ratio_chan_vese_over_ng"] = NumberOrNull(FitTimeRatio(ev));
  }
  if (ev.markers) j["markers"] = MarkersJson(*ev.markers);
  if (ev.grid) j["grid_markers"] = GridJson(*ev.grid);
  return j;
}

std::string PerFrameCsv(const DatasetEvaluation& ev) {
  std::string csv = "frame,exact_parts,tracked_parts,hausdorff_ng_px,hausdorff_chan_vese_px,"
                    "hausdorff_segmentation_px,swaps,marker_mean_px\n";
  auto num = [](double v) { return std::isfinite(v) ? std::to_string(v) : std::string(); };
  for (const FrameScore& f : ev.per_frame) {
    csv += std::to_string(f.frame) + "," + std::to_string(f.exact_parts) + "," + std::to_string(f.tracked_parts) +
           "," + num(f.hausdorff_ng) + "," + num(f.hausdorff_chan_vese) + "," + num(f.hausdorff_segmentation) + "," +
           std::to_string(f.swaps) + "," + num(f.marker_mean) + "\n";
  }
  return csv;
}

double FitTimeRatio(const DatasetEvaluation& ev) {
  if (!ev.chan_vese || ev.given_track || !(ev.ng_times.fit_s > 0)) return NAN;
  return ev.chan_vese_times.fit_s / ev.ng_times.fit_s;
}

std::string EvaluationTable(const DatasetEvaluation& ev, const std::string& dataset_name) {
  std::string text;
  const dataset::DatasetInfo& info = ev.info;
  const bool given_track = ev.given_track;
  const int frames = ev.frames;
  const TrackingScore& ng_stats = ev.ng;
  const TrackingScore cv_stats = ev.chan_vese ? *ev.chan_vese : TrackingScore{};
  const bool chan_vese = ev.chan_vese.has_value();
  const TrackerTimes& nt = ev.ng_times;
  const double ratio = FitTimeRatio(ev);
  text += fmt::sprintf("%s (%s), %d frames, %dx%d\n", info.object.c_str(), dataset_name.c_str(), frames, info.width,
                       info.height);
  text += fmt::sprintf("  segmentation error E (eq. 1)      proposed %.5f   classical HSV %.5f\n", ev.e_proposed,
                       ev.e_classical);
  text += fmt::sprintf("  %-32s %12s %12s\n", "tracking", "NG", "Chan-Vese");
  // "-" where nothing was measured (Chan-Vese not run, or every frame lost), never "nan".
  auto cell = [](double v, int decimals) {
    return std::isfinite(v) ? fmt::sprintf("%.*f", decimals, v) : std::string("-");
  };
  auto cvnum = [&](double v) { return chan_vese ? v : NAN; };
  auto row = [&](const char* name, double ng, double cv, int decimals) {
    text += fmt::sprintf("  %-32s %12s %12s\n", name, cell(ng, decimals).c_str(), cell(cvnum(cv), decimals).c_str());
  };
  const bool ng_measured = ng_stats.measured > 0, cv_measured = cv_stats.measured > 0;
  row("mean Hausdorff (px)", ng_stats.Mean(), cv_stats.Mean(), 3);
  row("max Hausdorff (px)", ng_measured ? ng_stats.hausdorff_max : NAN, cv_measured ? cv_stats.hausdorff_max : NAN, 3);
  row("mean Hausdorff / diameter", ng_stats.MeanNorm(), cv_stats.MeanNorm(), 4);
  if (!given_track) {
    const long moved = std::max<long>(1, nt.fitted + nt.lost - 1);
    const TrackerTimes& ct = ev.chan_vese_times;
    const double cv_fit = chan_vese ? MsPerFrame(ct.fit_s, std::max<long>(1, ct.fitted + ct.lost - 1)) : NAN;
    const std::string times_ratio = std::isfinite(ratio) ? "   (Chan-Vese / NG " + cell(ratio, 1) + "x)" : "";
    text += fmt::sprintf("  %-32s %12s %12s%s\n", "fit time per motion frame (ms)",
                         cell(MsPerFrame(nt.fit_s, moved), 4).c_str(), cell(cv_fit, 4).c_str(), times_ratio.c_str());
    text += fmt::sprintf("  %-32s %12.4f\n", "NG pipeline per frame (ms)",
                         TrackerTimesToJson(nt)["per_frame_ms"].get<double>());
  }
  text += fmt::sprintf("  %-32s %12ld %12ld\n", "lost frames", ng_stats.lost, chan_vese ? cv_stats.lost : 0L);
  text += fmt::sprintf("  %-32s %12ld\n", "frames with node order swaps", ng_stats.swap_frames);
  if (ev.markers) {
    const MarkerScore& m = *ev.markers;
    text += fmt::sprintf(
        "  per-marker error (px)            mean %.3f, first %d frames %.3f, last %d %.3f (drift %+.3f); "
        "without the frame-0 offset %.3f\n",
        m.mean_px, m.window_frames, m.first_window_px, m.window_frames, m.last_window_px,
        m.last_window_px - m.first_window_px, m.displacement_mean_px);
  }
  if (ev.grid) {
    text += fmt::sprintf("  per-grid-point error (px)        mean %.3f (%d grid nodes)\n", ev.grid->mean_px,
                         ev.grid->pairs);
  }
  return text;
}

std::string TrackSummary(const RecordingTrack& result, const std::string& track_file, const std::string& method) {
  std::string text;
  const TrackerTimes& t = result.times;
  const int node_count = result.track.node_count, contour_node_count = result.contour_node_count;
  text += fmt::sprintf("%s: %ld frames, %d nodes (%d on the contour, %d grid), method %s\n", track_file.c_str(),
                       t.frames, node_count, contour_node_count, node_count - contour_node_count, method.c_str());
  text += fmt::sprintf("object colour O_c: %s\n", ToString(result.color).c_str());
  text += fmt::sprintf(
      "frames: %ld fitted (%ld of them back in the first frame's outline: nodes realigned), "
      "%ld held (no motion), %ld lost\n",
      t.fitted, t.realigned, t.held, t.lost);
  const long moved = std::max<long>(1, t.fitted + t.lost - 1);
  text += fmt::sprintf(
      "time: first frame %.2f ms (colour GNG %.2f, contour GNG %.2f); per motion frame: threshold %.3f, "
      "median %.3f, edges %.3f, fit %.3f ms; motion test %.3f ms/frame\n",
      1e3 * t.first_frame_s, 1e3 * t.color_gng_s, 1e3 * t.contour_gng_s, MsPerFrame(t.segmentation.threshold_s, moved),
      MsPerFrame(t.segmentation.median_s, moved), MsPerFrame(t.segmentation.edges_s, moved), MsPerFrame(t.fit_s, moved),
      MsPerFrame(t.motion_s, std::max<long>(1, t.frames - 1)));
  return text;
}

}  // namespace softbench::vision
