// softbench report: one self-contained HTML page of a dataset and of the results that lie in it
// (track, eval, check), with plots drawn by gnuplot (common/gnuplot_plot.h) and overlays by OpenCV.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/gnuplot_plot.h"
#include "common/json_input.h"
#include "common/output_guard.h"
#include "common/temporary_folder.h"
#include "dataset/dataset.h"
#include "dataset/image_file.h"
#include "learning/model_store.h"
#include "report/html_page.h"
#include "report/overlay_image.h"
#include "report/report_plots.h"

namespace softbench::apps {

namespace {
namespace fs = std::filesystem;

struct ReportArgs {
  std::string dataset;
  std::string out;         // default DATASET/report.html
  std::string model;       // optional: predicted contours
  std::string track;       // default DATASET/track.csv when present
  std::string eval_json;   // default DATASET/eval.json when present
  std::string per_frame;   // default DATASET/eval-per-frame.csv when present
  std::string check_json;  // default DATASET/check.json when present
};

// The file a result option names: the option's value, else the conventional name in the dataset when
// such a file exists, else none ("").
std::string ResultFile(const std::string& given, const fs::path& root, const char* conventional) {
  if (!given.empty()) return given;
  const fs::path p = root / conventional;
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? p.string() : "";
}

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

std::vector<std::pair<std::string, std::string>> ReadResultTable(const std::string& path) {
  nlohmann::json json;
  try {
    json = ParseJson(ReadFile(path), path);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  std::vector<std::pair<std::string, std::string>> rows;
  Flatten(json, "", rows);
  return rows;
}

// The frame of the deepest squeeze: the largest total contact force (simulated), else the largest
// sum of finger encoder counts (a recording: the fingers closed furthest).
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

std::string Fixed(double v, int digits = 2) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

void Run(const ReportArgs& a) {
  const auto started = std::chrono::steady_clock::now();
  const dataset::DatasetPaths paths{a.dataset};
  std::error_code ec;
  if (!fs::is_directory(paths.root, ec)) throw InputError(a.dataset + ": no such dataset folder");
  const std::string out = a.out.empty() ? (paths.root / "report.html").string() : a.out;
  const std::string track_path = ResultFile(a.track, paths.root, "track.csv");
  const std::string eval_path = ResultFile(a.eval_json, paths.root, "eval.json");
  const std::string per_frame_path = ResultFile(a.per_frame, paths.root, "eval-per-frame.csv");
  const std::string check_path = ResultFile(a.check_json, paths.root, "check.json");

  // Outputs never overwrite inputs, and a bad --out is found before the work.
  std::vector<fs::path> inputs = paths.Contents();
  for (const std::string& p : {track_path, eval_path, per_frame_path, check_path, a.model}) {
    if (!p.empty()) inputs.push_back(p);
  }
  const std::vector<NamedOutput> outputs = {{"--out", out}};
  CheckOutputsSpareInputs(outputs, inputs);
  CheckOutputFilesWritable(outputs);

  // Read everything first: a malformed file is an error before anything is drawn.
  const dataset::DatasetInfo info = dataset::ReadInfo(paths.Info());
  const auto sensors = dataset::ReadSensors(paths.Sensors(), info.frame_count);
  std::vector<dataset::StateSample> state;
  std::vector<std::vector<dataset::Point2>> contours;
  std::vector<std::vector<dataset::LabeledPoint>> markers;
  if (info.has_truth) {
    state = dataset::ReadState(paths.State(), info.frame_count);
    contours = dataset::ReadContours(paths.Contours(), info.frame_count);
    markers = dataset::ReadLabeledPoints(paths.Markers(), info.frame_count);
  }
  std::optional<dataset::Track> track;
  if (!track_path.empty()) track = dataset::ReadTrackOfDataset(track_path, info, paths.Info());
  std::optional<CsvTable> per_frame;
  if (!per_frame_path.empty()) per_frame = ReadPerFrame(per_frame_path);
  std::vector<std::pair<std::string, std::string>> eval_rows, check_rows;
  if (!eval_path.empty()) eval_rows = ReadResultTable(eval_path);
  if (!check_path.empty()) check_rows = ReadResultTable(check_path);
  std::optional<learning::ContourModel> model;
  if (!a.model.empty()) model = learning::LoadModel(a.model);

  const int deepest = DeepestFrame(sensors, state);
  const cv::Mat frame = cv::imread(paths.Frame(deepest).string(), cv::IMREAD_COLOR);
  if (frame.empty()) throw InputError(paths.Frame(deepest).string() + ": missing or unreadable frame");

  // The plots, drawn by one gnuplot run into a private folder, then inlined into the page.
  const TemporaryFolder scratch("softbench-report");
  std::vector<PlotJob> jobs;
  std::vector<std::string> captions;
  auto add_plot = [&](Plot plot, const std::string& caption) {
    jobs.push_back({std::move(plot), scratch.path() / ("plot" + std::to_string(jobs.size()) + ".png")});
    captions.push_back(caption);
  };
  const std::vector<report::FingerEvents> events = info.has_truth ? report::FingerEventsOf(state) : std::vector<report::FingerEvents>{};
  for (int f = 0; f < 3; ++f) {
    add_plot(report::FingerSensorPlot(sensors, f, info.has_truth ? &events[f] : nullptr),
             "sensors.csv, finger F" + std::to_string(f + 1));
  }
  if (info.has_truth) {
    add_plot(report::ForceTorquePlot(state), "truth/state.csv: force1..3_N and torque1..3_Nm");
    add_plot(report::OutlinePlot(contours, markers, info.fps), "truth/contours.csv and truth/markers.csv");
  }
  if (per_frame) add_plot(report::EvalErrorPlot(*per_frame, per_frame_path, info.fps), per_frame_path);
  if (track) add_plot(report::TrajectoryPlot(*track, info.width, info.height), track_path);
  RenderPlots(jobs);

  // The overlay at the deepest squeeze, scaled up when the frame is small.
  report::OverlayLayers layers;
  layers.label = "frame " + std::to_string(deepest) + " (deepest squeeze)";
  if (info.has_truth) {
    layers.exact_contour = contours[deepest];
    layers.markers = markers[deepest];
  }
  if (track && track->frames[deepest].status != dataset::TrackStatus::kLost) layers.tracked_nodes = track->frames[deepest].nodes;
  if (model) {
    const auto& s = sensors[deepest];
    Eigen::VectorXd raw(6);
    raw << s.finger_counts[0], s.finger_counts[1], s.finger_counts[2], s.strain_counts[0], s.strain_counts[1], s.strain_counts[2];
    layers.predicted_contour = model->PredictContour(raw);
  }
  // Small frames scaled up to about 640 px wide, so the contour, markers and legend can be told apart.
  const int scale = std::max(1, std::min(4, 640 / std::max(1, info.width)));
  const fs::path overlay_png = scratch.path() / "overlay.png";
  dataset::WriteImageFile(overlay_png, report::DrawOverlay(frame, layers, scale));

  // The page.
  report::HtmlPage page("softbench report: " + info.object + " (" + paths.root.filename().string() + ")");
  page.AddTable({{"dataset", paths.root.string()},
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
  page.AddHeading("Finger sensors");
  for (int f = 0; f < 3; ++f, ++next) page.AddImage(jobs[next].png, captions[next]);
  if (info.has_truth) {
    page.AddHeading("True force and torque");
    page.AddImage(jobs[next].png, captions[next]), ++next;
    page.AddHeading("Outline change and hidden markers");
    page.AddImage(jobs[next].png, captions[next]), ++next;
  }
  page.AddHeading("Tracking error against time");
  if (per_frame) {
    page.AddImage(jobs[next].png, captions[next]), ++next;
  } else {
    page.AddNote("No per-frame evaluation: run softbench eval DATASET --per-frame DATASET/eval-per-frame.csv (or give --per-frame).");
  }
  page.AddHeading("Node trajectories");
  if (track) {
    page.AddImage(jobs[next].png, captions[next]), ++next;
  } else {
    page.AddNote("No track: run softbench track DATASET --out DATASET/track.csv (or give --track).");
  }
  page.AddHeading("Deepest squeeze");
  std::string overlay_caption = paths.Frame(deepest).string() + ", frame " + std::to_string(deepest) + " at " +
                                Fixed(sensors[deepest].time_s) + " s";
  if (info.has_truth) {
    overlay_caption += ", total contact force " + Fixed(state[deepest].contact_force_N[0] + state[deepest].contact_force_N[1] +
                                                         state[deepest].contact_force_N[2]) + " N";
  }
  if (model) overlay_caption += "; magenta: " + a.model + " predicted from the frame's sensors";
  page.AddImage(overlay_png, overlay_caption);
  if (!info.has_truth) page.AddNote("No exact contour or markers on a recording: tracked nodes only.");
  if (!eval_rows.empty()) {
    page.AddHeading("Evaluation (" + eval_path + ")");
    page.AddTable(eval_rows);
  }
  if (!check_rows.empty()) {
    page.AddHeading("Truth checks (" + check_path + ")");
    page.AddTable(check_rows);
  }
  const std::string html = page.Render();
  WriteFileAtomically(out, html);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("report of %s: %zu plots and the frame %d overlay%s, %.1f MB, %.1f s\n", a.dataset.c_str(), jobs.size(),
              deepest, info.has_truth ? "" : " (a recording: no truth parts)", html.size() / 1e6, seconds);
  std::printf("%s\n", WrittenLine(outputs).c_str());
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "One HTML page of a dataset: sensors, truth, tracking and evaluation plots");
  cmd->add_option("DATASET", a->dataset, "Dataset folder")->required();
  cmd->add_option("--out", a->out, "HTML file to write (default: DATASET/report.html)");
  cmd->add_option("--model", a->model, "Model JSON: draw its contour predicted from the sensors");
  cmd->add_option("--track", a->track, "track.csv to plot (default: DATASET/track.csv when present)");
  cmd->add_option("--eval-json", a->eval_json, "eval --json output (default: DATASET/eval.json when present)");
  cmd->add_option("--per-frame", a->per_frame, "eval --per-frame CSV (default: DATASET/eval-per-frame.csv when present)");
  cmd->add_option("--check-json", a->check_json, "check --json output (default: DATASET/check.json when present)");
  cmd->callback([a] { Run(*a); });
}

}  // namespace softbench::apps
