#include "experiments/unseen_force_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/json_number.h"
#include "common/output_guard.h"
#include "geometry/mask_boundary.h"
#include "learning/contour_resampling.h"
#include "learning/model_store.h"
#include "sim/dataset_writer.h"
#include "sim/interaction_script.h"
#include "vision/contour_tracker.h"
#include "vision/frame_source.h"
#include "vision/track_recording.h"

namespace softbench::experiments {
namespace fs = std::filesystem;
using dataset::Point2;
using dataset::TrackStatus;

namespace {

// Tracker parameters of `softbench track` with its defaults (the model file does not record tracker
// parameters): grid points too when the dataset has a grid, as `track --grid auto` does.
vision::ContourTrackerParams DefaultTrackParams(const dataset::DatasetInfo& info) {
  vision::ContourTrackerParams p;
  if (info.has_grid) {
    p.segmentation.detect_grid = true;
    p.segmentation.close_ksize = 7;
  }
  p.Validate();
  return p;
}

// Runs the tracker over every frame of `dir` and writes DIR/track.csv. `contour_nodes`: how many of
// the nodes (the first ones) lie on the contour; the rest are grid nodes.
dataset::Track TrackDataset(const fs::path& dir, bool progress, int* contour_nodes) {
  vision::FrameSource source(dir);
  const vision::ContourTrackerParams params = DefaultTrackParams(*source.info());
  vision::RecordingTrack result = vision::TrackRecording(source, params, std::nullopt, progress);
  WriteFileAtomically(dir / "track.csv", dataset::TrackToCsv(result.track));
  *contour_nodes = result.contour_node_count;
  return std::move(result.track);
}

// The provenance file `trained_path` of the training dataset, when it is one of the exact truth files
// (truth/markers.csv, truth/grid.csv), names the same file of the compare dataset; empty otherwise.
fs::path TruthCounterpart(const std::string& trained_path, const fs::path& compare_dir) {
  const fs::path p(trained_path);
  const std::string name = p.filename().string();
  if ((name == "markers.csv" || name == "grid.csv") && p.parent_path().filename() == "truth") {
    return compare_dir / "truth" / name;
  }
  return {};
}

// Fig. 11/12 of the paper: the frame of the strongest unseen grasp, enlarged, with the exact contour
// (magenta line), the tracked nodes (red dots), the network's estimate for this unseen grasp (blue stars)
// and the network's contour for the nearest training grasp (yellow circles: the modelled contour).
cv::Mat DrawOverlay(const cv::Mat& bgr, const std::vector<Point2>& exact, const std::vector<Point2>& tracked,
                    const std::vector<Point2>& estimated, const std::vector<Point2>& modelled,
                    const std::string& caption) {
  constexpr int kScale = 3;  // frames are small; draw on an enlarged copy
  cv::Mat pic;
  cv::resize(bgr, pic, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
  const auto px = [&](const Point2& p) {
    return cv::Point(static_cast<int>(std::lround((p.x + 0.5) * kScale - 0.5)),
                     static_cast<int>(std::lround((p.y + 0.5) * kScale - 0.5)));
  };
  // The exact boundary piece by piece (a jump of more than 2 px starts the next piece).
  std::vector<std::vector<cv::Point>> lines(1);
  for (size_t i = 0; i < exact.size(); ++i) {
    if (i > 0 && std::hypot(exact[i].x - exact[i - 1].x, exact[i].y - exact[i - 1].y) > 2) lines.emplace_back();
    lines.back().push_back(px(exact[i]));
  }
  cv::polylines(pic, lines, false, cv::Scalar(255, 0, 255), 1, cv::LINE_AA);
  for (const auto& p : modelled) cv::circle(pic, px(p), 5, cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
  for (const auto& p : estimated) cv::drawMarker(pic, px(p), cv::Scalar(255, 80, 0), cv::MARKER_STAR, 9, 1);
  for (const auto& p : tracked) cv::circle(pic, px(p), 2, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
  // Legend.
  const auto text = [&](const std::string& s, int row, const cv::Scalar& colour) {
    cv::putText(pic, s, cv::Point(6, 16 + 16 * row), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3,
                cv::LINE_AA);
    cv::putText(pic, s, cv::Point(6, 16 + 16 * row), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  };
  text(caption, 0, cv::Scalar(255, 255, 255));
  text("line: exact boundary   dots: tracked nodes", 1, cv::Scalar(255, 0, 255));
  text("stars: network estimate (unseen grasp)", 2, cv::Scalar(255, 120, 0));
  text("circles: network at the nearest training grasp", 3, cv::Scalar(0, 220, 255));
  return pic;
}

// The `p` quantile of `v` (nearest rank); NaN when empty.
double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::lround(p * (v.size() - 1)))];
}

}  // namespace

std::string JoinDegrees(const std::vector<double>& v) {
  std::string s;
  char buffer[32];
  for (size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%s%.2f", i ? ", " : "", v[i]);
    s += buffer;
  }
  return s;
}

std::vector<double> UnseenPeaks(std::vector<double> trained) {
  if (trained.empty()) return {};
  std::sort(trained.begin(), trained.end());
  trained.erase(std::unique(trained.begin(), trained.end()), trained.end());
  std::vector<double> unseen;
  for (size_t i = 0; i + 1 < trained.size(); ++i) unseen.push_back(0.5 * (trained[i] + trained[i + 1]));
  const double range = trained.back() - trained.front();
  // A single trained level has no range: go 15 % of the level itself beyond it.
  unseen.push_back(trained.back() + kBeyondFraction * (range > 0 ? range : trained.back()));
  return unseen;
}

std::vector<int> SqueezeFrames(const std::vector<dataset::SensorSample>& sensors,
                               const std::vector<dataset::StateSample>& state) {
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& s : sensors) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], s.finger_counts[i]);
      hi[i] = std::max(hi[i], s.finger_counts[i]);
    }
  }
  std::vector<int> frames;
  for (size_t f = 0; f < sensors.size(); ++f) {
    const auto& force = state[f].contact_force_N;
    const bool contact = *std::max_element(force.begin(), force.end()) > kContactForceN;
    double closure = 0;
    for (int i = 0; i < 3; ++i) {
      closure += hi[i] > lo[i] ? (sensors[f].finger_counts[i] - lo[i]) / (hi[i] - lo[i]) / 3 : 0;
    }
    if (contact || closure > kClosureFraction) frames.push_back(static_cast<int>(f));
  }
  return frames;
}

std::vector<int> Subsample(const std::vector<int>& frames, int count) {
  if (static_cast<int>(frames.size()) <= count) return frames;
  std::vector<int> out;
  for (int i = 0; i < count; ++i) out.push_back(frames[static_cast<size_t>(i) * frames.size() / count]);
  return out;
}

NodePairing PairByNearest(const learning::SampleSet& trained, const dataset::Track& track, int first_model,
                          int first_track) {
  if (trained.size() == 0) throw InputError("the model's training set is empty");
  const auto first = std::min_element(trained.frames.begin(), trained.frames.end());
  const Eigen::VectorXd rest = trained.outputs.col(first - trained.frames.begin());
  if (track.frames.empty() || track.frames[0].status == TrackStatus::kLost) {
    throw InputError("the compare track is lost on frame 0; cannot pair its nodes with the model's");
  }
  const std::vector<Point2>& nodes = track.frames[0].nodes;
  if (first_track >= static_cast<int>(nodes.size()) && first_model < trained.node_count) {
    throw InputError("the compare track has no nodes beyond its first " + std::to_string(first_track) +
                     " to pair with the model's " + std::to_string(trained.node_count - first_model) + " grid nodes");
  }
  NodePairing pairing;
  pairing.method = "nearest in frame 0";
  for (int k = first_model; k < trained.node_count; ++k) {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t j = first_track; j < nodes.size(); ++j) {
      const double d = std::hypot(nodes[j].x - rest(2 * k), nodes[j].y - rest(2 * k + 1));
      if (d < best_d) best_d = d, best = static_cast<int>(j);
    }
    pairing.node.push_back(best);
    pairing.mean_px += best_d / (trained.node_count - first_model);
    pairing.max_px = std::max(pairing.max_px, best_d);
  }
  return pairing;
}

std::vector<Point2> ExactBoundary(const cv::Mat& mask) {
  const std::vector<geometry::PixelChain> pieces = geometry::ExternalContourChains(mask > 127);
  std::vector<Point2> boundary;
  for (const auto& piece : pieces) {
    size_t start = 0;
    if (!boundary.empty()) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < piece.size(); ++i) {
        const double d = std::hypot(piece[i].x - boundary.back().x, piece[i].y - boundary.back().y);
        if (d < best) best = d, start = i;
      }
    }
    for (size_t i = 0; i < piece.size(); ++i) {
      const cv::Point& p = piece[(start + i) % piece.size()];
      boundary.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
    }
  }
  return boundary;
}


CompareRun PlanCompareRun(const UnseenForceOptions& options) {
  // The model and the very samples it was trained on (the baselines need them).
  const std::string model_file = options.model.string();
  std::error_code ec;  // a name too long for the system is no model file either
  if (!fs::is_regular_file(options.model, ec)) throw InputError(model_file + ": no such model file");
  CompareRun run;
  run.model = learning::LoadModel(model_file);
  const learning::ContourModel& model = run.model;
  for (int i = 0; i < learning::kInputCount; ++i) {
    if (model.input_normalization.names[i] != learning::kInputNames[i]) {
      throw InputError(model_file + ": input " + std::to_string(i) + " is '" + model.input_normalization.names[i] +
                       "', expected '" + learning::kInputNames[i] + "'");
    }
  }
  // An explicit scene is checked before the slow work.
  std::optional<fs::path> scene_path;
  if (!options.scene.empty()) scene_path = sim::ResolveScene(options.scene, options.scenes_dir);
  if (!fs::is_directory(model.training.dataset, ec)) {
    throw InputError("model " + model_file + ": its training dataset " + model.training.dataset +
                     " no longer exists (compare needs the training samples; regenerate it or retrain)");
  }
  // A model of a real recording has no simulated scene to replay at unseen forces.
  dataset::RequireTruth(dataset::ReadInfo(dataset::DatasetPaths{model.training.dataset}.Info()),
                        model.training.dataset, "compare");
  run.sets = learning::LoadTrainTestSetsOf(model, model_file);
  const dataset::DatasetInfo& trained = run.sets.info;

  // The scene at unseen force levels, same frame size and rate, another seed.
  if (!scene_path) {
    scene_path = sim::ResolveScene(!trained.scene.empty() ? trained.scene : model.object, options.scenes_dir);
  }
  sim::Scene& scene = run.scene;
  scene = sim::LoadScene(*scene_path);
  if (!trained.scene.empty() && scene.name != trained.scene) {
    run.warnings.push_back("the model was trained on scene " + trained.scene + ", comparing on scene " + scene.name);
  }
  if (scene.script.cycles.empty()) throw InputError("scene " + scene.name + ": script.cycles is empty");
  for (const auto& c : scene.script.cycles) run.trained_peaks_deg.push_back(c.peak_deg);
  run.unseen_peaks_deg = UnseenPeaks(run.trained_peaks_deg);
  const std::vector<double>& unseen = run.unseen_peaks_deg;
  std::vector<sim::CycleSpec> cycles;
  for (size_t i = 0; i < unseen.size(); ++i) {
    sim::CycleSpec c = scene.script.cycles[i % scene.script.cycles.size()];
    c.peak_deg = unseen[i];
    cycles.push_back(c);
  }
  scene.script.cycles = cycles;
  scene.render.width = trained.width;
  scene.render.height = trained.height;
  scene.render.fps = trained.fps;
  scene.render.frames = options.frames.value_or(trained.frame_count);
  scene.Validate("scene " + scene.name + " at unseen force levels " + JoinDegrees(unseen) + " deg");
  run.seed = options.seed.value_or(trained.seed + 1);
  if (run.seed == trained.seed) {
    run.warnings.push_back("--seed " + std::to_string(run.seed) + " is the training dataset's seed");
  }
  run.out = options.out.empty() ? fs::path("out") / ("compare_" + scene.name) : options.out;
  // The model, what it was trained on and the scene are never replaced by the compare run's outputs.
  std::vector<fs::path> inputs = dataset::DatasetPaths{model.training.dataset}.Contents();
  inputs.insert(inputs.end(), {options.model, model.training.track, model.training.grid, *scene_path, options.track});
  std::vector<NamedOutput> outputs = {{"--out", run.out}};
  outputs.insert(outputs.end(), options.other_outputs.begin(), options.other_outputs.end());
  CheckOutputsSpareInputs(outputs, inputs);
  return run;
}

void SimulateCompareRun(const UnseenForceOptions& options, CompareRun* run_in_out) {
  CompareRun& run = *run_in_out;
  const sim::Scene& scene = run.scene;
  sim::GenerateOptions generate;
  generate.out_dir = run.out;
  generate.force = options.force;
  generate.seed = run.seed;
  generate.progress = options.progress;
  // --reuse: a compare dataset this command wrote before for the same scene and seed (another model of the
  // same training dataset, e.g. one trained on the exact markers) is not simulated again.
  if (options.reuse && fs::is_regular_file(dataset::DatasetPaths{run.out}.Info())) {
    const dataset::DatasetInfo old = dataset::ReadInfo(dataset::DatasetPaths{run.out}.Info());
    run.reused = old.scene == scene.name && old.seed == run.seed && old.width == scene.render.width &&
                 old.height == scene.render.height && old.fps == scene.render.fps &&
                 old.frame_count == scene.render.frames;
    if (!run.reused) {
      throw InputError("--reuse: " + run.out.string() + " is a dataset of scene " + old.scene + ", seed " +
                       std::to_string(old.seed) + ", " + std::to_string(old.frame_count) + " frames " +
                       std::to_string(old.width) + "x" + std::to_string(old.height) +
                       ", not of this comparison (use another --out, or --force to replace it)");
    }
  }
  if (!run.reused) run.simulate_seconds = sim::GenerateDataset(scene, generate).seconds;
}

namespace {

// The compare run's reference nodes, the same tracker (or the same exact truth files) the model was
// trained on, and how the model's nodes map onto them.
struct References {
  dataset::Track track;
  fs::path track_file;
  int contour_nodes = -1;  // compare-track nodes on the contour; -1: all (exact markers)
  NodePairing pairing;
  learning::ContourResampling compare_resampling;  // the model's, for the compare track's contour nodes
  std::vector<int> passthrough;                     // compare-track node of each passed-through model node
};

References LoadReferences(const CompareRun& run, const UnseenForceOptions& options, const dataset::DatasetInfo& info) {
  const learning::ContourModel& model = run.model;
  const std::string model_file = options.model.string();
  const fs::path& out = run.out;
  References refs;
  dataset::Track& track = refs.track;
  int& contour_nodes = refs.contour_nodes;
  NodePairing& pairing = refs.pairing;
  const fs::path truth_track = TruthCounterpart(model.training.track, out);
  if (!truth_track.empty()) {
    track = learning::ReadTrackOrMarkers(truth_track, info.frame_count, dataset::ImageSize{info.width, info.height});
    refs.track_file = truth_track;
  } else if (options.track.empty()) {
    track = TrackDataset(out, options.progress, &contour_nodes);
    refs.track_file = out / "track.csv";
  } else {
    // A track of this compare run made beforehand (e.g. by the tracker build that made the training
    // track): read, not re-tracked.
    const std::string track_file = options.track.string();
    track = dataset::ReadTrack(track_file, -1, dataset::ImageSize{info.width, info.height});
    if (track.frames.size() != static_cast<size_t>(info.frame_count)) {
      throw InputError("--track " + track_file + " has " + std::to_string(track.frames.size()) +
                       " frames, the compare run " + std::to_string(info.frame_count));
    }
    contour_nodes = options.contour_nodes        ? *options.contour_nodes
                    : model.resampling.enabled() ? model.resampling.contour_nodes
                                                 : track.node_count;
    if (contour_nodes < 3 || contour_nodes > track.node_count) {
      throw InputError("--contour-nodes = " + std::to_string(contour_nodes) + ", expected 3.." +
                       std::to_string(track.node_count) + " (the nodes of " + track_file + ")");
    }
    refs.track_file = fs::weakly_canonical(fs::absolute(options.track));
  }
  const int track_file_nodes = track.node_count;  // before grid points are appended
  if (!model.training.grid.empty()) {
    const fs::path truth_grid = TruthCounterpart(model.training.grid, out);
    if (truth_grid.empty()) {
      throw InputError("model " + model_file + ": grid points from " + model.training.grid +
                       " cannot be reproduced on the compare dataset (only truth/grid.csv or truth/markers.csv can)");
    }
    track = learning::AppendNodes(track, learning::ReadTrackOrMarkers(truth_grid, info.frame_count),
                                  truth_track.empty() ? "track.csv" : truth_track.string(), truth_grid.string());
  }
  // A resampling model: the references are the compare run's contours resampled the same way (same
  // mode, points and centre), so reference node m is the boundary in the direction (or arc position) m,
  // as the model's output m is. Grid nodes the model passes through are paired as without resampling.
  const learning::ContourResampling& resampling = model.resampling;
  learning::ContourResampling& compare_resampling = refs.compare_resampling;
  std::vector<int>& passthrough = refs.passthrough;
  if (resampling.enabled()) {
    compare_resampling = resampling;
    compare_resampling.contour_nodes = truth_track.empty() ? contour_nodes : track_file_nodes;
    compare_resampling.input_nodes = compare_resampling.contour_nodes;
    const int grid_nodes = resampling.input_nodes - resampling.contour_nodes;
    if (grid_nodes > 0) {
      if (!truth_track.empty()) {
        if (track.node_count - track_file_nodes != grid_nodes) {
          throw InputError("model " + model_file + " passes " + std::to_string(grid_nodes) +
                           " grid nodes through, the compare run has " +
                           std::to_string(track.node_count - track_file_nodes));
        }
        for (int j = 0; j < grid_nodes; ++j) passthrough.push_back(track_file_nodes + j);
        pairing.method = "resampled, grid nodes: same ids";
      } else {
        pairing = PairByNearest(run.sets.all, track, resampling.points, compare_resampling.contour_nodes);
        passthrough = pairing.node;
        pairing.method = "resampled, grid nodes: nearest in frame 0";
      }
    } else {
      pairing.method = "resampled";
    }
    for (int k = 0; k < resampling.points; ++k) pairing.node.insert(pairing.node.begin() + k, k);
  } else if (!truth_track.empty()) {
    // Exact markers keep their ids: node k is node k.
    if (track.node_count != model.node_count) {
      throw InputError("model " + model_file + " has " + std::to_string(model.node_count) + " nodes, " +
                       truth_track.string() + " gives " + std::to_string(track.node_count));
    }
    pairing.method = "same ids";
    for (int k = 0; k < model.node_count; ++k) pairing.node.push_back(k);
  } else {
    pairing = PairByNearest(run.sets.all, track);
  }

  return refs;
}

// Per unseen force level (the script cycle each query frame falls in): each predictor's mean error.
void ScoreLevels(const CompareRun& run, double fps, UnseenForceReport* report_out) {
  UnseenForceReport& report = *report_out;
  const learning::ComparisonResult& result = report.result;
  const int q_count = static_cast<int>(report.query_frames.size());
  const std::vector<double>& unseen = run.unseen_peaks_deg;
  const learning::PredictorScore* const scores[3] = {&result.network, &result.nearest_neighbour,
                                                     &result.interpolation};
  for (size_t level = 0; level < unseen.size(); ++level) {
    LevelScore l;
    l.peak_deg = unseen[level];
    PredictorMeans sums{}, tracked_sums{};
    for (int q = 0; q < q_count; ++q) {
      const int cycle = sim::CycleIndexAt(run.scene.script, report.query_frames[q] / fps);
      if (static_cast<size_t>(cycle) % unseen.size() != level) continue;
      if (!report.tracked[q].empty()) {
        for (int i = 0; i < 3; ++i) tracked_sums[i] += scores[i]->tracked_per_query[q].mean_px;
        ++l.tracked_queries;
      }
      if (report.exact[q].empty()) continue;
      for (int i = 0; i < 3; ++i) sums[i] += scores[i]->exact_per_query[q].mean_px;
      ++l.exact_queries;
    }
    for (int i = 0; i < 3; ++i) {
      l.exact_mean_px[i] = l.exact_queries ? sums[i] / l.exact_queries : NAN;
      l.tracked_mean_px[i] = l.tracked_queries ? tracked_sums[i] / l.tracked_queries : NAN;
    }
    report.levels.push_back(l);
  }

}

// How unseen the queries are (Coverage): near and far of the model's test samples' p90 distance.
Coverage ScoreCoverage(const CompareRun& run, const UnseenForceReport& report) {
  const learning::ComparisonResult& result = report.result;
  const int q_count = static_cast<int>(report.query_frames.size());
  const learning::PredictorScore* const scores[3] = {&result.network, &result.nearest_neighbour,
                                                     &result.interpolation};
  Coverage coverage;
  const std::vector<double>& query_distance = result.predictions.nearest_distance;
  std::vector<double> test_distance;
  if (run.sets.test.size() > 0) {
    test_distance = learning::PredictWithBaselines(run.model, run.sets.train, run.sets.test.inputs).nearest_distance;
  }
  coverage.test_p90 = Quantile(test_distance, 0.9);
  coverage.test_median = Quantile(test_distance, 0.5);
  coverage.query_median = Quantile(query_distance, 0.5);
  coverage.query_p90 = Quantile(query_distance, 0.9);
  PredictorMeans group_sums[2] = {{}, {}};
  int counts[2] = {0, 0};
  for (int q = 0; q < q_count; ++q) {
    if (report.exact[q].empty()) continue;
    const int far = std::isfinite(coverage.test_p90) && query_distance[q] > coverage.test_p90;
    for (int i = 0; i < 3; ++i) group_sums[far][i] += scores[i]->exact_per_query[q].mean_px;
    ++counts[far];
  }
  PredictorMeans* const group_means[2] = {&coverage.near_exact_mean_px, &coverage.far_exact_mean_px};
  for (int g = 0; g < 2; ++g) {
    for (int i = 0; i < 3; ++i) (*group_means[g])[i] = counts[g] ? group_sums[g][i] / counts[g] : NAN;
  }
  coverage.near_queries = counts[0];
  coverage.far_queries = counts[1];

  return coverage;
}

}  // namespace

UnseenForceReport ScoreCompareRun(const CompareRun& run, const UnseenForceOptions& options) {
  const learning::ContourModel& model = run.model;
  const fs::path& out = run.out;
  const dataset::DatasetPaths paths{out};
  const dataset::DatasetInfo info = dataset::ReadInfo(paths.Info());
  const References refs = LoadReferences(run, options, info);
  const dataset::Track& track = refs.track;
  const int contour_nodes = refs.contour_nodes;
  const learning::ContourResampling& resampling = model.resampling;
  const learning::ContourResampling& compare_resampling = refs.compare_resampling;
  const std::vector<int>& passthrough = refs.passthrough;
  UnseenForceReport report;
  report.track = refs.track_file;
  report.pairing = refs.pairing;
  const NodePairing& pairing = report.pairing;

  // The queries: squeezing frames, at most options.queries of them.
  const auto sensors = dataset::ReadSensors(paths.Sensors(), info.frame_count);
  const auto state = dataset::ReadState(paths.State(), info.frame_count);
  // A model trained without its recording's first squeeze cycles (the object settling into the hand) is
  // queried without them too: the compare run settles the same way.
  std::vector<int> squeezing = SqueezeFrames(sensors, state);
  if (model.training.skip_cycles > 0) {
    const std::vector<int> cycle_of_frame = learning::DetectSqueezeCycles(sensors);
    squeezing.erase(std::remove_if(squeezing.begin(), squeezing.end(),
                                   [&](int f) { return cycle_of_frame[f] < model.training.skip_cycles; }),
                    squeezing.end());
  }
  report.query_frames = Subsample(squeezing, options.queries);
  const std::vector<int>& query_frames = report.query_frames;
  if (query_frames.empty()) throw InputError(out.string() + ": no frame where the fingers squeeze the object");
  const int q_count = static_cast<int>(query_frames.size());
  Eigen::MatrixXd& raw = report.raw_inputs;
  raw.resize(learning::kInputCount, q_count);
  std::vector<std::vector<Point2>>& tracked = report.tracked;
  std::vector<std::vector<Point2>>& exact = report.exact;
  tracked.assign(q_count, {});
  exact.assign(q_count, {});
  for (int q = 0; q < q_count; ++q) {
    const int f = query_frames[q];
    raw.col(q) = learning::InputsOf(sensors[f]);
    const dataset::TrackFrame& tf = track.frames[f];
    if (tf.status != TrackStatus::kLost && resampling.enabled()) {
      const std::vector<Point2> contour(tf.nodes.begin(), tf.nodes.begin() + compare_resampling.contour_nodes);
      tracked[q] = learning::ResampleContour(contour, compare_resampling);
      for (int node : passthrough) tracked[q].push_back(tf.nodes[node]);
    } else if (tf.status != TrackStatus::kLost) {
      for (int node : pairing.node) tracked[q].push_back(tf.nodes[node]);
    }
    const cv::Mat mask = cv::imread(paths.Mask(f).string(), cv::IMREAD_GRAYSCALE);
    if (mask.empty()) throw InputError(paths.Mask(f).string() + ": cannot read the exact mask");
    exact[q] = ExactBoundary(mask);
  }

  // Queries outside the training ranges make the network extrapolate (as `predict` warns): count them
  // per input, at more than kOutsideFraction of the range beyond it.
  const Eigen::MatrixXd normalised = model.input_normalization.Normalize(raw);
  for (int q = 0; q < q_count; ++q) {
    bool any = false;
    for (int i = 0; i < learning::kInputCount; ++i) {
      const double v = normalised(i, q);
      if (v < -kOutsideFraction || v > 1 + kOutsideFraction) ++report.outside[i], any = true;
    }
    report.outside_any += any;
  }

  // Network and baselines, scored against the tracked and the exact contours. Grid nodes lie inside
  // the object, not on its boundary: against the exact boundary only the model nodes paired with
  // contour nodes are scored.
  for (int k = 0; k < model.node_count; ++k) {
    const bool contour_node = resampling.enabled() ? k < resampling.points
                                                   : contour_nodes < 0 || pairing.node[k] < contour_nodes;
    if (contour_node) report.on_contour.push_back(k);
  }
  report.has_grid_nodes = static_cast<int>(report.on_contour.size()) < model.node_count && !report.on_contour.empty();
  const std::vector<int> exact_nodes = report.has_grid_nodes ? report.on_contour : std::vector<int>{};  // empty: all
  report.result = learning::CompareWithBaselines(model, run.sets.train, raw, tracked, exact, exact_nodes);
  // The tracker itself against the exact boundary: what the tracked references are worth.
  learning::ContourError& tracker = report.tracker_vs_exact;
  int tracker_n = 0;
  for (int q = 0; q < q_count; ++q) {
    if (tracked[q].empty() || exact[q].empty()) continue;
    const learning::ContourError e =
        learning::CompareToPolygon(learning::NodesWithIds(tracked[q], exact_nodes), exact[q]);
    tracker.mean_px += e.mean_px, tracker.hausdorff_px += e.hausdorff_px, ++tracker_n;
  }
  if (tracker_n) tracker.mean_px /= tracker_n, tracker.hausdorff_px /= tracker_n;

  ScoreLevels(run, info.fps, &report);
  report.coverage = ScoreCoverage(run, report);
  // Fig. 11 of the paper: two training grasps with (nearly) the same finger positions and different
  // forces; the network's estimate a quarter and three quarters of the way from one to the other must lie
  // between their contours, nearer the closer one.
  const auto [pair_a, pair_b] = learning::FindForcePair(model, run.sets.train);
  if (pair_a >= 0) {
    for (const double w : {0.25, 0.75}) {
      report.between.push_back(learning::CheckBetweenTwoForces(model, run.sets.train, pair_a, pair_b, w));
    }
  }

  // The picture's query: the strongest unseen grasp (highest mean finger closure).
  for (int q = 1; q < q_count; ++q) {
    if (raw.col(q).head(3).sum() > raw.col(report.shown_query).head(3).sum()) report.shown_query = q;
  }
  return report;
}

cv::Mat DrawComparisonPicture(const CompareRun& run, const UnseenForceReport& report) {
  const int shown = report.shown_query;
  const int frame_number = report.query_frames[shown];
  const fs::path frame_file = dataset::DatasetPaths{run.out}.Frame(frame_number);
  const cv::Mat frame = cv::imread(frame_file.string(), cv::IMREAD_COLOR);
  if (frame.empty()) throw InputError(frame_file.string() + ": cannot read the frame");
  const learning::ComparisonResult& result = report.result;
  const int nearest = result.predictions.nearest[shown];
  const std::vector<Point2> modelled = run.model.PredictContour(run.sets.train.inputs.col(nearest));
  char caption[160];
  std::snprintf(caption, sizeof(caption), "%s frame %d: unseen grasp, network %.2f px (exact), NN %.2f px",
                run.scene.name.c_str(), frame_number, result.network.exact_per_query[shown].mean_px,
                result.nearest_neighbour.exact_per_query[shown].mean_px);
  return DrawOverlay(frame, report.exact[shown], report.tracked[shown],
                     learning::ContourColumn(result.predictions.network, shown), modelled, caption);
}

nlohmann::json ToJson(const CompareRun& run, const UnseenForceReport& report, const UnseenForceOptions& options,
                      const fs::path& picture) {
  const auto num = NumberOrNull;
  const learning::ComparisonResult& result = report.result;
  const learning::ContourModel& model = run.model;
  nlohmann::json j = learning::ComparisonToJson(result);
  j["model"] = fs::weakly_canonical(fs::absolute(options.model)).string();
  j["object"] = model.object;
  j["scene"] = run.scene.name;
  j["dataset"] = fs::weakly_canonical(fs::absolute(run.out)).string();
  j["training_dataset"] = model.training.dataset;
  j["seed"] = run.seed;
  j["frames"] = run.scene.render.frames;
  j["trained_peaks_deg"] = run.trained_peaks_deg;
  j["unseen_peaks_deg"] = run.unseen_peaks_deg;
  j["query_frames"] = report.query_frames;
  j["exact_nodes"] = report.on_contour.size();
  j["queries_outside_training_range"] = {{"any", report.outside_any}};
  for (int i = 0; i < learning::kInputCount; ++i) {
    j["queries_outside_training_range"][learning::kInputNames[i]] = report.outside[i];
  }
  j["tracked_nodes_vs_exact"] = {{"mean_px", report.tracker_vs_exact.mean_px},
                                 {"hausdorff_px", report.tracker_vs_exact.hausdorff_px}};
  nlohmann::json levels = nlohmann::json::array();
  for (const LevelScore& l : report.levels) {
    levels.push_back({{"peak_deg", l.peak_deg},
                      {"queries", l.exact_queries},
                      {"network_exact_mean_px", num(l.exact_mean_px[0])},
                      {"nearest_neighbour_exact_mean_px", num(l.exact_mean_px[1])},
                      {"interpolation_exact_mean_px", num(l.exact_mean_px[2])},
                      {"tracked_queries", l.tracked_queries},
                      {"network_tracked_mean_px", num(l.tracked_mean_px[0])},
                      {"nearest_neighbour_tracked_mean_px", num(l.tracked_mean_px[1])},
                      {"interpolation_tracked_mean_px", num(l.tracked_mean_px[2])}});
  }
  j["per_force_level"] = levels;
  const Coverage& c = report.coverage;
  const auto group = [&](int queries, const PredictorMeans& mean) {
    return nlohmann::json{{"queries", queries},
                          {"network_exact_mean_px", num(mean[0])},
                          {"nearest_neighbour_exact_mean_px", num(mean[1])},
                          {"interpolation_exact_mean_px", num(mean[2])}};
  };
  j["coverage"] = {{"near", group(c.near_queries, c.near_exact_mean_px)},
                   {"far", group(c.far_queries, c.far_exact_mean_px)},
                   {"query_nearest_distance", {{"median", num(c.query_median)}, {"p90", num(c.query_p90)}}},
                   {"test_nearest_distance", {{"median", num(c.test_median)}, {"p90", num(c.test_p90)}}}};
  // Per query, for analyses beyond the summary: frame, nearest training frame and input distance, and
  // each predictor's exact and tracked mean px (null without that reference).
  nlohmann::json per_query = {{"frame", report.query_frames}};
  std::vector<int> nearest_frame;
  for (int n : result.predictions.nearest) nearest_frame.push_back(run.sets.train.frames[n]);
  per_query["nearest_training_frame"] = nearest_frame;
  per_query["nearest_distance"] = result.predictions.nearest_distance;
  const std::pair<const char*, const learning::PredictorScore*> scores[] = {
      {"network", &result.network}, {"nearest_neighbour", &result.nearest_neighbour},
      {"interpolation", &result.interpolation}};
  for (const auto& [name, score] : scores) {
    nlohmann::json e = nlohmann::json::array(), t = nlohmann::json::array();
    for (size_t q = 0; q < report.query_frames.size(); ++q) {
      e.push_back(num(score->exact_per_query[q].mean_px));
      t.push_back(num(score->tracked_per_query[q].mean_px));
    }
    per_query[std::string(name) + "_exact_mean_px"] = e;
    per_query[std::string(name) + "_tracked_mean_px"] = t;
  }
  j["per_query"] = per_query;
  j["exact_reference"] = "outer boundaries of every region of truth/mask (all visible pieces)";
  j["node_pairing"] = {{"method", report.pairing.method},
                       {"mean_px", report.pairing.mean_px},
                       {"max_px", report.pairing.max_px}};
  j["resampling"] = learning::ToString(model.resampling.mode);
  j["track"] = report.track.string();
  j["between_two_forces"] = nlohmann::json::array();
  for (const auto& b : report.between) {
    j["between_two_forces"].push_back(learning::BetweenForcesToJson(b));
  }
  j["reused_dataset"] = run.reused;
  j["picture"] = picture.string();
  j["picture_frame"] = report.query_frames[report.shown_query];
  return j;
}

}  // namespace softbench::experiments
