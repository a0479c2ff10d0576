#include "report/dataset_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/gnuplot_plot.h"
#include "common/json_input.h"
#include "common/temporary_folder.h"
#include "dataset/image_file.h"
#include "learning/model_store.h"
#include "report/html_page.h"
#include "report/overlay_image.h"
#include "report/report_plots.h"

namespace softbench::report {
namespace fs = std::filesystem;

namespace {

// An eval --per-frame CSV: empty cells mean "not measured" and become NaN for the strict reader.
CsvTable ReadPerFrame(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line, text;
  while (std::getline(in, line)) {
    std::string row;
    size_t start = 0;
    for (size_t comma;; start = comma + 1) {
      comma = line.find(',', start);
      const std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      row += (start ? "," : "") + (cell.empty() ? std::string("nan") : cell);
      if (comma == std::string::npos) break;
    }
    text += row + "\n";
  }
  return ParseCsv(text, path, {"frame"}, /*allow_non_finite=*/true);
}

// Every number, string and boolean of a JSON result as "a.b[2]" = value rows (a result file's format
// may grow; the report shows what is there).
void Flatten(const nlohmann::json& value, const std::string& name, std::vector<std::pair<std::string, std::string>>& rows) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) Flatten(child, name.empty() ? key : name + "." + key, rows);
  } else if (value.is_array()) {
    // Short arrays of numbers (per finger) on one row; others element by element.
    bool scalars = value.size() <= 8;
    for (const auto& child : value) scalars = scalars && child.is_primitive();
    if (scalars) {
      std::string joined;
      for (const auto& child : value) joined += (joined.empty() ? "" : ", ") + JsonForMessage(child, 40);
      rows.push_back({name, "[" + joined + "]"});
    } else {
      for (size_t i = 0; i < value.size(); ++i) Flatten(value[i], name + "[" + std::to_string(i) + "]", rows);
    }
  } else if (value.is_null()) {
    rows.push_back({name, "n/a (not measured)"});
  } else if (value.is_number_float()) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value.get<double>());
    rows.push_back({name, buffer});
  } else {
    rows.push_back({name, value.is_string() ? value.get<std::string>() : value.dump()});
  }
}

std::string Fixed(double v, int digits = 2) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

}  // namespace

std::string ResultFile(const std::string& given, const fs::path& root, const char* conventional) {
  if (!given.empty()) return given;
  const fs::path p = root / conventional;
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? p.string() : "";
}

std::vector<std::pair<std::string, std::string>> ReadResultTable(const std::string& path) {
  const nlohmann::json json = ParseJson(ReadFile(path), path);
  std::vector<std::pair<std::string, std::string>> rows;
  Flatten(json, "", rows);
  return rows;
}

int DeepestFrame(const std::vector<dataset::SensorSample>& sensors, const std::vector<dataset::StateSample>& state) {
  int best = 0;
  double best_value = -1;
  for (size_t i = 0; i < std::max(sensors.size(), state.size()); ++i) {
    const double v = !state.empty() ? state[i].contact_force_N[0] + state[i].contact_force_N[1] + state[i].contact_force_N[2]
                                    : sensors[i].finger_counts[0] + sensors[i].finger_counts[1] + sensors[i].finger_counts[2];
    if (v > best_value) best = static_cast<int>(i), best_value = v;
  }
  return best;
}


std::vector<fs::path> ReportInputPaths(const ReportFiles& files) {
  std::vector<fs::path> inputs = dataset::DatasetPaths{files.dataset}.Contents();
  for (const std::string& p : {files.track, files.eval_json, files.per_frame, files.check_json, files.model}) {
    if (!p.empty()) inputs.push_back(p);
  }
  return inputs;
}

ReportInputs ReadReportInputs(const ReportFiles& files) {
  const dataset::DatasetPaths paths{files.dataset};
  ReportInputs in;
  in.files = files;
  in.info = dataset::ReadInfo(paths.Info());
  const dataset::DatasetInfo& info = in.info;
  in.sensors = dataset::ReadSensors(paths.Sensors(), info.frame_count);
  if (info.has_truth) {
    in.state = dataset::ReadState(paths.State(), info.frame_count);
    in.contours = dataset::ReadContours(paths.Contours(), info.frame_count);
    in.markers = dataset::ReadLabeledPoints(paths.Markers(), info.frame_count);
  }
  if (!files.track.empty()) in.track = dataset::ReadTrackOfDataset(files.track, info, paths.Info());
  if (!files.per_frame.empty()) in.per_frame = ReadPerFrame(files.per_frame);
  if (!files.eval_json.empty()) in.eval_rows = ReadResultTable(files.eval_json);
  if (!files.check_json.empty()) in.check_rows = ReadResultTable(files.check_json);
  if (!files.model.empty()) in.model = learning::LoadModel(files.model);
  in.deepest = DeepestFrame(in.sensors, in.state);
  in.deepest_frame = cv::imread(paths.Frame(in.deepest).string(), cv::IMREAD_COLOR);
  if (in.deepest_frame.empty()) throw InputError(paths.Frame(in.deepest).string() + ": missing or unreadable frame");
  return in;
}

namespace {

// The overlay at the deepest squeeze, scaled up to about 640 px wide when the frame is small, so the
// contour, markers and legend can be told apart.
cv::Mat DeepestSqueezeOverlay(const ReportInputs& in) {
  const int deepest = in.deepest;
  OverlayLayers layers;
  layers.label = "frame " + std::to_string(deepest) + " (deepest squeeze)";
  if (in.info.has_truth) {
    layers.exact_contour = in.contours[deepest];
    layers.markers = in.markers[deepest];
  }
  if (in.track && in.track->frames[deepest].status != dataset::TrackStatus::kLost) {
    layers.tracked_nodes = in.track->frames[deepest].nodes;
  }
  if (in.model) {
    const auto& s = in.sensors[deepest];
    Eigen::VectorXd raw(6);
    raw << s.finger_counts[0], s.finger_counts[1], s.finger_counts[2], s.strain_counts[0], s.strain_counts[1],
        s.strain_counts[2];
    layers.predicted_contour = in.model->PredictContour(raw);
  }
  return DrawOverlay(in.deepest_frame, layers, OverlayScale(in.info.width));
}

std::string OverlayCaption(const ReportInputs& in) {
  const int deepest = in.deepest;
  std::string caption = dataset::DatasetPaths{in.files.dataset}.Frame(deepest).string() + ", frame " +
                        std::to_string(deepest) + " at " + Fixed(in.sensors[deepest].time_s) + " s";
  if (in.info.has_truth) {
    const auto& force = in.state[deepest].contact_force_N;
    caption += ", total contact force " + Fixed(force[0] + force[1] + force[2]) + " N";
  }
  if (in.model) caption += "; magenta: " + in.files.model + " predicted from the frame's sensors";
  return caption;
}

}  // namespace

ReportPage MakeReportPage(const ReportInputs& in) {
  const dataset::DatasetInfo& info = in.info;
  const fs::path root = in.files.dataset;
  // The plots, drawn by one gnuplot run into a private folder, then inlined into the page.
  const TemporaryFolder scratch("softbench-report");
  std::vector<PlotJob> jobs;
  std::vector<std::string> captions;
  auto add_plot = [&](Plot plot, const std::string& caption) {
    jobs.push_back({std::move(plot), scratch.path() / ("plot" + std::to_string(jobs.size()) + ".png")});
    captions.push_back(caption);
  };
  const std::vector<FingerEvents> events = info.has_truth ? FingerEventsOf(in.state) : std::vector<FingerEvents>{};
  for (int f = 0; f < 3; ++f) {
    add_plot(FingerSensorPlot(in.sensors, f, info.has_truth ? &events[f] : nullptr),
             "sensors.csv, finger F" + std::to_string(f + 1));
  }
  if (info.has_truth) {
    add_plot(ForceTorquePlot(in.state), "truth/state.csv: force1..3_N and torque1..3_Nm");
    add_plot(OutlinePlot(in.contours, in.markers, info.fps), "truth/contours.csv and truth/markers.csv");
  }
  if (in.per_frame) add_plot(EvalErrorPlot(*in.per_frame, in.files.per_frame, info.fps), in.files.per_frame);
  if (in.track) add_plot(TrajectoryPlot(*in.track, info.width, info.height), in.files.track);
  RenderPlots(jobs);
  const fs::path overlay_png = scratch.path() / "overlay.png";
  dataset::WriteImageFile(overlay_png, DeepestSqueezeOverlay(in));

  HtmlPage page("softbench report: " + info.object + " (" + root.filename().string() + ")");
  page.AddTable({{"dataset", root.string()},
                 {"scene / object", info.scene + " / " + info.object},
                 {"frames", std::to_string(info.frame_count) + " at " + Fixed(info.fps, 1) + " fps, " +
                                std::to_string(info.width) + "x" + std::to_string(info.height)},
                 {"truth", info.has_truth ? "simulated: exact truth in truth/" : "a real recording: no truth/"},
                 {"software", info.software_version}});
  if (!info.has_truth) {
    page.AddNote("This is a real recording (dataset.json has_truth false): contact and breakaway marks, true force "
                 "and torque, outline change, hidden markers and the exact contour are left out.");
  }
  size_t next = 0;
  const auto add_next_image = [&] { page.AddImage(jobs[next].png, captions[next]), ++next; };
  page.AddHeading("Finger sensors");
  for (int f = 0; f < 3; ++f) add_next_image();
  if (info.has_truth) {
    page.AddHeading("True force and torque");
    add_next_image();
    page.AddHeading("Outline change and hidden markers");
    add_next_image();
  }
  page.AddHeading("Tracking error against time");
  if (in.per_frame) {
    add_next_image();
  } else {
    page.AddNote("No per-frame evaluation: run softbench eval DATASET --per-frame DATASET/eval-per-frame.csv (or "
                 "give --per-frame).");
  }
  page.AddHeading("Node trajectories");
  if (in.track) {
    add_next_image();
  } else {
    page.AddNote("No track: run softbench track DATASET --out DATASET/track.csv (or give --track).");
  }
  page.AddHeading("Deepest squeeze");
  page.AddImage(overlay_png, OverlayCaption(in));
  if (!info.has_truth) page.AddNote("No exact contour or markers on a recording: tracked nodes only.");
  if (!in.eval_rows.empty()) {
    page.AddHeading("Evaluation (" + in.files.eval_json + ")");
    page.AddTable(in.eval_rows);
  }
  if (!in.check_rows.empty()) {
    page.AddHeading("Truth checks (" + in.files.check_json + ")");
    page.AddTable(in.check_rows);
  }
  return {page.Render(), jobs.size()};
}

}  // namespace softbench::report
