// softbench compare: a trained contour model against the simulator on grasps it never saw (issue 4,
// point 5; Cretu et al. 2012, Figs. 11-12). The model's scene is replayed with its squeeze cycles moved
// to force levels between and beyond the trained ones and a new seed, rendered, tracked with the
// tracker the model was trained on, and the network's predicted contours are scored, with the
// nearest-neighbour and interpolation baselines, against the tracked nodes and the exact contours.
// A thin layer over sim/ (GenerateDataset), vision/ (ContourTracker) and learning/
// (CompareWithBaselines). Bad input throws InputError (exit 2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/json_number.h"
#include "common/output_guard.h"
#include "common/progress_bar.h"
#include "dataset/dataset.h"
#include "dataset/image_file.h"
#include "geometry/mask_boundary.h"
#include "learning/comparison.h"
#include "learning/contour_resampling.h"
#include "learning/model_store.h"
#include "learning/samples.h"
#include "learning/training_data.h"
#include "sim/dataset_writer.h"
#include "sim/interaction_script.h"
#include "sim/scene.h"
#include "vision/contour_tracker.h"
#include "vision/frame_source.h"
#include "vision/track_recording.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;
using dataset::Point2;
using dataset::TrackStatus;

// The force level beyond the highest trained one, as a fraction of the trained range (the paper's
// Fig. 11 also estimates a grasp outside the measured ones).
constexpr double kBeyondFraction = 0.15;
// A finger squeezes when its true contact force exceeds this (N); well above solver noise.
constexpr double kContactForceN = 0.05;
// A frame squeezes, too, when the mean finger closure exceeds this fraction of the encoder range
// above the open value.
constexpr double kClosureFraction = 0.25;

struct CompareFlags {
  std::string model;
  std::string scene;  // empty: the training dataset's scene, else the model's object
  std::string scenes_dir = sim::DefaultScenesDir().string();
  std::string out;      // empty: out/compare_SCENE
  std::string json;
  std::string picture;  // empty: OUT/compare.png
  std::optional<uint64_t> seed;  // default: the training dataset's seed + 1
  std::optional<int> frames;     // default: the training dataset's frame count
  int queries = 300;
  bool force = false;
  bool reuse = false;  // an existing compare dataset of the same scene, seed, size, rate and length is used as is
  bool quiet = false;
  std::string track;       // empty: track the compare run now; else a track.csv of it made beforehand
  std::optional<int> contour_nodes;  // with --track: its leading contour nodes (default: the model's, else all)
};

// Unseen force levels (proximal peak angles, deg) from the trained ones: the midpoint between each
// pair of consecutive distinct trained peaks, and one kBeyondFraction of the range beyond the highest.
std::vector<double> UnseenPeaks(std::vector<double> trained) {
  std::sort(trained.begin(), trained.end());
  trained.erase(std::unique(trained.begin(), trained.end()), trained.end());
  std::vector<double> unseen;
  for (size_t i = 0; i + 1 < trained.size(); ++i) unseen.push_back(0.5 * (trained[i] + trained[i + 1]));
  const double range = trained.back() - trained.front();
  // A single trained level has no range: go 15 % of the level itself beyond it.
  unseen.push_back(trained.back() + kBeyondFraction * (range > 0 ? range : trained.back()));
  return unseen;
}

std::string Join(const std::vector<double>& v) {
  std::string s;
  char buffer[32];
  for (size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%s%.2f", i ? ", " : "", v[i]);
    s += buffer;
  }
  return s;
}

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
dataset::Track TrackDataset(const fs::path& dir, bool quiet, int* contour_nodes) {
  vision::FrameSource source(dir);
  const vision::ContourTrackerParams params = DefaultTrackParams(*source.info());
  vision::RecordingTrack result = vision::TrackRecording(source, params, std::nullopt, !quiet);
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

// How the model's node k is found among the compare track's nodes.
struct NodePairing {
  std::string method;       // "same ids" or "nearest in frame 0"
  std::vector<int> node;    // compare-track node of model node k
  double mean_px = 0;       // mean frame-0 distance between paired nodes (0 for same ids)
  double max_px = 0;
};

// Pairs each model node with the nearest compare-track node on the first frames of both sequences
// (the object at rest, the hand open): the two trackers were started independently, so their node
// ids need not agree, but both sets are dense on the same rest contour. Model nodes first_model..
// (all when 0) are paired with compare-track nodes first_track.. only.
NodePairing PairByNearest(const learning::SampleSet& trained, const dataset::Track& track, int first_model = 0,
                          int first_track = 0) {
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

// Frames where the fingers squeeze the object: a true contact force on any finger (state.csv), or a
// mean encoder closure above kClosureFraction of its range (fingertips that press on a sponge from
// above may touch it on few frames, while the encoders show every squeeze).
std::vector<int> SqueezeFrames(const std::vector<dataset::SensorSample>& sensors,
                               const std::vector<dataset::StateSample>& state) {
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& s : sensors) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], s.finger_counts[i]), hi[i] = std::max(hi[i], s.finger_counts[i]);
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

// The exact visible boundary of a frame, from its exact mask: every connected region's outer boundary
// (pixel centres, as OpenCV traces them), not only the largest region's (truth/contours.csv). When the
// fingers cut the object's image into pieces the tracker follows all of them, so the reference must
// too. The pieces are joined into one polygon, largest first (geometry's RegionSize), each started at
// its pixel nearest to the previous piece's end, so the joins are the shortest gaps (across a finger)
// and add little spurious boundary.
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

// At most `count` of `frames`, evenly spread.
std::vector<int> Subsample(const std::vector<int>& frames, int count) {
  if (static_cast<int>(frames.size()) <= count) return frames;
  std::vector<int> out;
  for (int i = 0; i < count; ++i) out.push_back(frames[static_cast<size_t>(i) * frames.size() / count]);
  return out;
}

// Fig. 11/12 of the paper: the frame of the strongest unseen grasp, enlarged, with the exact contour
// (magenta line), the tracked nodes (red dots), the network's estimate for this unseen grasp (blue stars)
// and the network's contour for the nearest training grasp (yellow circles: the modelled contour).
cv::Mat DrawComparison(const cv::Mat& bgr, const std::vector<Point2>& exact, const std::vector<Point2>& tracked,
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

void PrintRow(const char* name, const learning::PredictorScore& s) {
  std::printf("  %-20s %10.3f %10.3f %10.3f %10.3f\n", name, s.tracked.mean_px, s.tracked.hausdorff_px,
              s.exact.mean_px, s.exact.hausdorff_px);
}

double Gain(double network, double nn) { return nn > 0 ? 1 - network / nn : NAN; }

// One force level's mean errors of network / nearest neighbour / interpolation over `count` queries.
// A level can get no query: its cycle lies beyond the compared frames, or none of its frames squeezes.
std::string LevelMeans(const double* mean, int count) {
  if (count == 0) return "     n/a (no query)";
  char text[64];
  std::snprintf(text, sizeof text, "%8.3f / %8.3f / %8.3f  (%d)", mean[0], mean[1], mean[2], count);
  return text;
}

void RunCompare(const CompareFlags& flags) {
  // 1. The model and the very samples it was trained on (the baselines need them).
  std::error_code ec;  // a name too long for the system is no model file either
  if (!fs::is_regular_file(flags.model, ec)) throw InputError(flags.model + ": no such model file");
  const learning::ContourModel model = learning::LoadModel(flags.model);
  for (int i = 0; i < learning::kInputCount; ++i) {
    if (model.input_normalization.names[i] != learning::kInputNames[i]) {
      throw InputError(flags.model + ": input " + std::to_string(i) + " is '" + model.input_normalization.names[i] +
                       "', expected '" + learning::kInputNames[i] + "'");
    }
  }
  // An explicit scene is checked before the slow work.
  std::optional<fs::path> scene_path;
  if (!flags.scene.empty()) scene_path = sim::ResolveScene(flags.scene, flags.scenes_dir);
  if (!fs::is_directory(model.training.dataset, ec)) {
    throw InputError("model " + flags.model + ": its training dataset " + model.training.dataset +
                     " no longer exists (compare needs the training samples; regenerate it or retrain)");
  }
  // A model of a real recording has no simulated scene to replay at unseen forces.
  dataset::RequireTruth(dataset::ReadInfo(dataset::DatasetPaths{model.training.dataset}.Info()),
                        model.training.dataset, "compare");
  const learning::TrainTestSets sets = learning::LoadTrainTestSetsOf(model, flags.model);
  const dataset::DatasetInfo& trained = sets.info;

  // 2. The scene at unseen force levels, same frame size and rate, another seed.
  if (!scene_path) {
    scene_path = sim::ResolveScene(!trained.scene.empty() ? trained.scene : model.object, flags.scenes_dir);
  }
  sim::Scene scene = sim::LoadScene(*scene_path);
  if (!trained.scene.empty() && scene.name != trained.scene) {
    std::fprintf(stderr, "warning: the model was trained on scene %s, comparing on scene %s\n", trained.scene.c_str(),
                 scene.name.c_str());
  }
  if (scene.script.cycles.empty()) throw InputError("scene " + scene.name + ": script.cycles is empty");
  std::vector<double> trained_peaks;
  for (const auto& c : scene.script.cycles) trained_peaks.push_back(c.peak_deg);
  const std::vector<double> unseen = UnseenPeaks(trained_peaks);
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
  scene.render.frames = flags.frames.value_or(trained.frame_count);
  scene.Validate("scene " + scene.name + " at unseen force levels " + Join(unseen) + " deg");
  const uint64_t seed = flags.seed.value_or(trained.seed + 1);
  if (seed == trained.seed) {
    std::fprintf(stderr, "warning: --seed %llu is the training dataset's seed\n", static_cast<unsigned long long>(seed));
  }
  const fs::path out = flags.out.empty() ? fs::path("out") / ("compare_" + scene.name) : fs::path(flags.out);
  // The model, what it was trained on and the scene are never replaced by the compare run's outputs.
  std::vector<fs::path> inputs = dataset::DatasetPaths{model.training.dataset}.Contents();
  inputs.insert(inputs.end(), {flags.model, model.training.track, model.training.grid, *scene_path, flags.track});
  CheckOutputsSpareInputs({{"--out", out}, {"--json", flags.json}, {"--picture", flags.picture}}, inputs);
  sim::GenerateOptions generate;
  generate.out_dir = out;
  generate.force = flags.force;
  generate.seed = seed;
  generate.progress = !flags.quiet;
  // --reuse: a compare dataset this command wrote before for the same scene and seed (another model of the
  // same training dataset, e.g. one trained on the exact markers) is not simulated again.
  bool reused = false;
  if (flags.reuse && fs::is_regular_file(dataset::DatasetPaths{out}.Info())) {
    const dataset::DatasetInfo old = dataset::ReadInfo(dataset::DatasetPaths{out}.Info());
    reused = old.scene == scene.name && old.seed == seed && old.width == scene.render.width &&
             old.height == scene.render.height && old.fps == scene.render.fps &&
             old.frame_count == scene.render.frames;
    if (!reused) {
      throw InputError("--reuse: " + out.string() + " is a dataset of scene " + old.scene + ", seed " +
                       std::to_string(old.seed) + ", " + std::to_string(old.frame_count) + " frames " +
                       std::to_string(old.width) + "x" + std::to_string(old.height) +
                       ", not of this comparison (use another --out, or --force to replace it)");
    }
  }
  sim::GenerateSummary summary;
  if (!reused) summary = sim::GenerateDataset(scene, generate);
  std::printf("scene %s: trained peaks %s deg -> unseen %s deg; %d frames %dx%d, seed %llu -> %s (%s)\n",
              scene.name.c_str(), Join(trained_peaks).c_str(), Join(unseen).c_str(), scene.render.frames,
              trained.width, trained.height, static_cast<unsigned long long>(seed), out.string().c_str(),
              reused ? "reused" : (std::to_string(static_cast<int>(std::lround(summary.seconds))) + " s").c_str());

  // 3. The reference nodes: the same tracker (or the same exact truth files) the model was trained on.
  const dataset::DatasetPaths paths{out};
  const dataset::DatasetInfo info = dataset::ReadInfo(paths.Info());
  dataset::Track track;
  int contour_nodes = -1;  // compare-track nodes on the contour; -1: all (exact markers)
  NodePairing pairing;
  const fs::path truth_track = TruthCounterpart(model.training.track, out);
  if (!truth_track.empty()) {
    track = learning::ReadTrackOrMarkers(truth_track, info.frame_count, dataset::ImageSize{info.width, info.height});
  } else {
    if (flags.track.empty()) {
      track = TrackDataset(out, flags.quiet, &contour_nodes);
    } else {
      // A track of this compare run made beforehand (e.g. by the tracker build that made the training
      // track): read, not re-tracked.
      track = dataset::ReadTrack(flags.track, -1, dataset::ImageSize{info.width, info.height});
      if (track.frames.size() != static_cast<size_t>(info.frame_count)) {
        throw InputError("--track " + flags.track + " has " + std::to_string(track.frames.size()) +
                         " frames, the compare run " + std::to_string(info.frame_count));
      }
      contour_nodes = flags.contour_nodes                ? *flags.contour_nodes
                      : model.resampling.enabled()        ? model.resampling.contour_nodes
                                                          : track.node_count;
      if (contour_nodes < 3 || contour_nodes > track.node_count) {
        throw InputError("--contour-nodes = " + std::to_string(contour_nodes) + ", expected 3.." +
                         std::to_string(track.node_count) + " (the nodes of " + flags.track + ")");
      }
    }
  }
  const int track_file_nodes = track.node_count;  // before grid points are appended
  if (!model.training.grid.empty()) {
    const fs::path truth_grid = TruthCounterpart(model.training.grid, out);
    if (truth_grid.empty()) {
      throw InputError("model " + flags.model + ": grid points from " + model.training.grid +
                       " cannot be reproduced on the compare dataset (only truth/grid.csv or truth/markers.csv can)");
    }
    track = learning::AppendNodes(track, learning::ReadTrackOrMarkers(truth_grid, info.frame_count),
                                  truth_track.empty() ? "track.csv" : truth_track.string(), truth_grid.string());
  }
  // A resampling model: the references are the compare run's contours resampled the same way (same
  // mode, points and centre), so reference node m is the boundary in the direction (or arc position) m,
  // as the model's output m is. Grid nodes the model passes through are paired as without resampling.
  const learning::ContourResampling& resampling = model.resampling;
  learning::ContourResampling compare_resampling;  // the model's, for the compare track's contour nodes
  std::vector<int> passthrough;                     // compare-track node of each passed-through model node
  if (resampling.enabled()) {
    compare_resampling = resampling;
    compare_resampling.contour_nodes = truth_track.empty() ? contour_nodes : track_file_nodes;
    compare_resampling.input_nodes = compare_resampling.contour_nodes;
    const int grid_nodes = resampling.input_nodes - resampling.contour_nodes;
    if (grid_nodes > 0) {
      if (!truth_track.empty()) {
        if (track.node_count - track_file_nodes != grid_nodes) {
          throw InputError("model " + flags.model + " passes " + std::to_string(grid_nodes) +
                           " grid nodes through, the compare run has " +
                           std::to_string(track.node_count - track_file_nodes));
        }
        for (int j = 0; j < grid_nodes; ++j) passthrough.push_back(track_file_nodes + j);
        pairing.method = "resampled, grid nodes: same ids";
      } else {
        pairing = PairByNearest(sets.all, track, resampling.points, compare_resampling.contour_nodes);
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
      throw InputError("model " + flags.model + " has " + std::to_string(model.node_count) + " nodes, " +
                       truth_track.string() + " gives " + std::to_string(track.node_count));
    }
    pairing.method = "same ids";
    for (int k = 0; k < model.node_count; ++k) pairing.node.push_back(k);
  } else {
    pairing = PairByNearest(sets.all, track);
  }

  // 4. The queries: squeezing frames, at most --queries of them.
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
  const std::vector<int> query_frames = Subsample(squeezing, flags.queries);
  if (query_frames.empty()) throw InputError(out.string() + ": no frame where the fingers squeeze the object");
  const int q_count = static_cast<int>(query_frames.size());
  Eigen::MatrixXd raw(learning::kInputCount, q_count);
  std::vector<std::vector<Point2>> tracked(q_count), exact(q_count);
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
  constexpr double kOutsideFraction = 0.1;
  const Eigen::MatrixXd normalised = model.input_normalization.Normalize(raw);
  std::vector<int> outside(learning::kInputCount, 0);
  int outside_any = 0;
  for (int q = 0; q < q_count; ++q) {
    bool any = false;
    for (int i = 0; i < learning::kInputCount; ++i) {
      const double v = normalised(i, q);
      if (v < -kOutsideFraction || v > 1 + kOutsideFraction) ++outside[i], any = true;
    }
    outside_any += any;
  }

  // 5. Network and baselines, scored against the tracked and the exact contours. Grid nodes lie inside
  // the object, not on its boundary: against the exact boundary only the model nodes paired with
  // contour nodes are scored.
  std::vector<int> on_contour;
  for (int k = 0; k < model.node_count; ++k) {
    const bool contour_node = resampling.enabled() ? k < resampling.points
                                                   : contour_nodes < 0 || pairing.node[k] < contour_nodes;
    if (contour_node) on_contour.push_back(k);
  }
  const bool has_grid_nodes = static_cast<int>(on_contour.size()) < model.node_count && !on_contour.empty();
  const std::vector<int> exact_nodes = has_grid_nodes ? on_contour : std::vector<int>{};  // empty: all
  const learning::ComparisonResult result =
      learning::CompareWithBaselines(model, sets.train, raw, tracked, exact, exact_nodes);
  std::printf("%d queries (squeezing frames; %d with tracked nodes, %d with an exact contour); node pairing: %s",
              result.queries, result.tracked_references, result.exact_references, pairing.method.c_str());
  if (pairing.method.find("nearest") != std::string::npos) {
    std::printf(" (mean %.2f px, max %.2f px)", pairing.mean_px, pairing.max_px);
  }
  std::printf("\n  %-20s %10s %10s %10s %10s\n", "px", "tracked", "tracked", "exact", "exact");
  std::printf("  %-20s %10s %10s %10s %10s\n", "predictor", "mean", "Hausdorff", "mean", "Hausdorff");
  PrintRow("network", result.network);
  PrintRow("nearest_neighbour", result.nearest_neighbour);
  PrintRow("interpolation", result.interpolation);
  if (has_grid_nodes) {
    std::printf("  (exact: the %zu contour nodes of the %d; the rest are grid nodes, inside the outline)\n",
                on_contour.size(), model.node_count);
  }
  // The tracker itself against the exact boundary: what the tracked references are worth.
  learning::ContourError tracker{0, 0};
  int tracker_n = 0;
  for (int q = 0; q < q_count; ++q) {
    if (tracked[q].empty() || exact[q].empty()) continue;
    const learning::ContourError e =
        learning::CompareToPolygon(learning::NodesWithIds(tracked[q], exact_nodes), exact[q]);
    tracker.mean_px += e.mean_px, tracker.hausdorff_px += e.hausdorff_px, ++tracker_n;
  }
  if (tracker_n) tracker.mean_px /= tracker_n, tracker.hausdorff_px /= tracker_n;
  std::printf("  %-20s %10s %10s %10.3f %10.3f\n", "(tracked nodes)", "", "", tracker.mean_px, tracker.hausdorff_px);
  std::printf("  network gain over nearest neighbour (mean error): tracked %+.1f %%, exact %+.1f %%\n",
              100 * Gain(result.network.tracked.mean_px, result.nearest_neighbour.tracked.mean_px),
              100 * Gain(result.network.exact.mean_px, result.nearest_neighbour.exact.mean_px));

  // Per force level (the script cycle each query frame falls in): exact mean error of each predictor.
  std::vector<nlohmann::json> levels;
  std::printf("  per unseen force level, exact (and tracked) mean px: network / nearest neighbour / interpolation "
              "(queries)\n");
  for (size_t level = 0; level < unseen.size(); ++level) {
    double sums[3] = {0, 0, 0}, tracked_sums[3] = {0, 0, 0};
    int n = 0, tracked_n = 0;
    for (int q = 0; q < q_count; ++q) {
      const int cycle = sim::CycleIndexAt(scene.script, query_frames[q] / info.fps);
      if (static_cast<size_t>(cycle) % unseen.size() != level) continue;
      if (!tracked[q].empty()) {
        tracked_sums[0] += result.network.tracked_per_query[q].mean_px;
        tracked_sums[1] += result.nearest_neighbour.tracked_per_query[q].mean_px;
        tracked_sums[2] += result.interpolation.tracked_per_query[q].mean_px;
        ++tracked_n;
      }
      if (exact[q].empty()) continue;
      sums[0] += result.network.exact_per_query[q].mean_px;
      sums[1] += result.nearest_neighbour.exact_per_query[q].mean_px;
      sums[2] += result.interpolation.exact_per_query[q].mean_px;
      ++n;
    }
    const double mean[3] = {n ? sums[0] / n : NAN, n ? sums[1] / n : NAN, n ? sums[2] / n : NAN};
    double tracked_mean[3];
    for (int i = 0; i < 3; ++i) tracked_mean[i] = tracked_n ? tracked_sums[i] / tracked_n : NAN;
    std::printf("    %6.2f deg: %s; tracked %s\n", unseen[level], LevelMeans(mean, n).c_str(),
                LevelMeans(tracked_mean, tracked_n).c_str());
    const auto num = NumberOrNull;
    levels.push_back({{"peak_deg", unseen[level]},
                      {"queries", n},
                      {"network_exact_mean_px", num(mean[0])},
                      {"nearest_neighbour_exact_mean_px", num(mean[1])},
                      {"interpolation_exact_mean_px", num(mean[2])},
                      {"tracked_queries", tracked_n},
                      {"network_tracked_mean_px", num(tracked_mean[0])},
                      {"nearest_neighbour_tracked_mean_px", num(tracked_mean[1])},
                      {"interpolation_tracked_mean_px", num(tracked_mean[2])}});
  }

  std::printf("  queries outside the training input range (> 10 %% of it): %d of %d (", outside_any, q_count);
  for (int i = 0; i < learning::kInputCount; ++i) std::printf("%s%s %d", i ? ", " : "", learning::kInputNames[i], outside[i]);
  std::printf(")\n");

  // How unseen the queries are: each query's distance (normalised inputs) to its nearest training
  // sample, against the same distance for the model's own held-out test samples. Queries no farther
  // from the training set than the test samples are, in effect, test samples; the errors are split at
  // the test set's 90th percentile so the network is also scored where nearest neighbour has no close
  // training grasp to return.
  const auto quantile = [](std::vector<double> v, double p) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(std::lround(p * (v.size() - 1)))];
  };
  const std::vector<double>& query_distance = result.predictions.nearest_distance;
  std::vector<double> test_distance;
  if (sets.test.size() > 0) {
    test_distance = learning::PredictWithBaselines(model, sets.train, sets.test.inputs).nearest_distance;
  }
  const double test_p90 = quantile(test_distance, 0.9);
  nlohmann::json coverage;
  {
    const auto num = NumberOrNull;
    // Exact mean px of each predictor over the queries nearer (0) and farther (1) than test_p90.
    double sums[2][3] = {{0, 0, 0}, {0, 0, 0}};
    int counts[2] = {0, 0};
    for (int q = 0; q < q_count; ++q) {
      if (exact[q].empty()) continue;
      const int far = std::isfinite(test_p90) && query_distance[q] > test_p90;
      sums[far][0] += result.network.exact_per_query[q].mean_px;
      sums[far][1] += result.nearest_neighbour.exact_per_query[q].mean_px;
      sums[far][2] += result.interpolation.exact_per_query[q].mean_px;
      ++counts[far];
    }
    std::printf("  nearest training input (normalised distance): queries median %.4f, p90 %.4f; the model's test "
                "samples median %.4f, p90 %.4f\n",
                quantile(query_distance, 0.5), quantile(query_distance, 0.9), quantile(test_distance, 0.5), test_p90);
    const char* group_name[2] = {"near", "far"};
    for (int g = 0; g < 2; ++g) {
      const double mean[3] = {counts[g] ? sums[g][0] / counts[g] : NAN, counts[g] ? sums[g][1] / counts[g] : NAN,
                              counts[g] ? sums[g][2] / counts[g] : NAN};
      std::printf("    %s queries (%s the test p90): %d, exact mean px network / NN / interpolation %.3f / %.3f / "
                  "%.3f\n",
                  group_name[g], g ? "farther than" : "within", counts[g], mean[0], mean[1], mean[2]);
      coverage[group_name[g]] = {{"queries", counts[g]},
                                 {"network_exact_mean_px", num(mean[0])},
                                 {"nearest_neighbour_exact_mean_px", num(mean[1])},
                                 {"interpolation_exact_mean_px", num(mean[2])}};
    }
    coverage["query_nearest_distance"] = {{"median", num(quantile(query_distance, 0.5))},
                                          {"p90", num(quantile(query_distance, 0.9))}};
    coverage["test_nearest_distance"] = {{"median", num(quantile(test_distance, 0.5))}, {"p90", num(test_p90)}};
  }

  // Fig. 11 of the paper: two training grasps with (nearly) the same finger positions and different
  // forces; the network's estimate a quarter and three quarters of the way from one to the other must lie
  // between their contours, nearer the closer one.
  std::vector<learning::BetweenForcesCheck> between;
  const auto [pair_a, pair_b] = learning::FindForcePair(model, sets.train);
  if (pair_a >= 0) {
    for (const double w : {0.25, 0.75}) {
      between.push_back(learning::CheckBetweenTwoForces(model, sets.train, pair_a, pair_b, w));
    }
    std::printf("  between two forces (Fig. 11): training frames %d and %d (fingers %.3f apart, forces %.3f, "
                "normalised)\n",
                between[0].frame_a, between[0].frame_b, between[0].finger_distance, between[0].force_distance);
    for (const auto& c : between) {
      if (c.moving_nodes == 0) {
        std::printf("    w = %.2f: no node moves >= 1 px between the two grasps (their forces do not change the "
                    "contour); estimate %.2f px from a, %.2f px from b\n",
                    c.weight, c.distance_to_a_px, c.distance_to_b_px);
        continue;
      }
      std::printf("    w = %.2f: %d moving nodes, mean position %.2f along a -> b, %.0f %% between, %.2f px to a, "
                  "%.2f px to b: %s\n",
                  c.weight, c.moving_nodes, c.mean_t, 100 * c.between_fraction, c.distance_to_a_px,
                  c.distance_to_b_px, c.nearer_closer ? "nearer the closer force" : "NOT nearer the closer force");
    }
  } else {
    std::printf("  between two forces (Fig. 11): no two training grasps with the same finger positions\n");
  }

  // 6. The picture: the strongest unseen grasp (highest mean finger closure among the queries).
  int shown = 0;
  for (int q = 1; q < q_count; ++q) {
    if (raw.col(q).head(3).sum() > raw.col(shown).head(3).sum()) shown = q;
  }
  const fs::path picture = flags.picture.empty() ? out / "compare.png" : fs::path(flags.picture);
  const cv::Mat frame = cv::imread(paths.Frame(query_frames[shown]).string(), cv::IMREAD_COLOR);
  if (frame.empty()) throw InputError(paths.Frame(query_frames[shown]).string() + ": cannot read the frame");
  const int nearest = result.predictions.nearest[shown];
  const std::vector<Point2> modelled = model.PredictContour(sets.train.inputs.col(nearest));
  char caption[160];
  std::snprintf(caption, sizeof(caption), "%s frame %d: unseen grasp, network %.2f px (exact), NN %.2f px",
                scene.name.c_str(), query_frames[shown], result.network.exact_per_query[shown].mean_px,
                result.nearest_neighbour.exact_per_query[shown].mean_px);
  const cv::Mat pic = DrawComparison(frame, exact[shown], tracked[shown],
                                     learning::ContourColumn(result.predictions.network, shown), modelled, caption);
  dataset::WriteImageFile(picture, pic);
  std::printf("picture: %s (frame %d)\n", picture.string().c_str(), query_frames[shown]);

  // 7. The numbers as JSON: ComparisonToJson's object plus where they come from.
  if (!flags.json.empty()) {
    nlohmann::json j = nlohmann::json::parse(learning::ComparisonToJson(result));
    j["model"] = fs::weakly_canonical(fs::absolute(flags.model)).string();
    j["object"] = model.object;
    j["scene"] = scene.name;
    j["dataset"] = fs::weakly_canonical(fs::absolute(out)).string();
    j["training_dataset"] = model.training.dataset;
    j["seed"] = seed;
    j["frames"] = info.frame_count;
    j["trained_peaks_deg"] = trained_peaks;
    j["unseen_peaks_deg"] = unseen;
    j["query_frames"] = query_frames;
    j["exact_nodes"] = on_contour.size();
    j["queries_outside_training_range"] = {{"any", outside_any}};
    for (int i = 0; i < learning::kInputCount; ++i) j["queries_outside_training_range"][learning::kInputNames[i]] = outside[i];
    j["tracked_nodes_vs_exact"] = {{"mean_px", tracker.mean_px}, {"hausdorff_px", tracker.hausdorff_px}};
    j["per_force_level"] = levels;
    j["coverage"] = coverage;
    // Per query, for analyses beyond the summary: frame, nearest training frame and input distance, and
    // each predictor's exact and tracked mean px (null without that reference).
    {
      const auto num = NumberOrNull;
      nlohmann::json per_query = {{"frame", query_frames}};
      std::vector<int> nearest_frame;
      for (int n : result.predictions.nearest) nearest_frame.push_back(sets.train.frames[n]);
      per_query["nearest_training_frame"] = nearest_frame;
      per_query["nearest_distance"] = query_distance;
      const std::pair<const char*, const learning::PredictorScore*> scores[] = {
          {"network", &result.network}, {"nearest_neighbour", &result.nearest_neighbour},
          {"interpolation", &result.interpolation}};
      for (const auto& [name, score] : scores) {
        nlohmann::json e = nlohmann::json::array(), t = nlohmann::json::array();
        for (int q = 0; q < q_count; ++q) {
          e.push_back(num(score->exact_per_query[q].mean_px));
          t.push_back(num(score->tracked_per_query[q].mean_px));
        }
        per_query[std::string(name) + "_exact_mean_px"] = e;
        per_query[std::string(name) + "_tracked_mean_px"] = t;
      }
      j["per_query"] = per_query;
    }
    j["exact_reference"] = "outer boundaries of every region of truth/mask (all visible pieces)";
    j["node_pairing"] = {{"method", pairing.method}, {"mean_px", pairing.mean_px}, {"max_px", pairing.max_px}};
    j["resampling"] = learning::ToString(resampling.mode);
    j["track"] = !truth_track.empty() ? truth_track.string()
                 : flags.track.empty() ? (out / "track.csv").string()
                                       : fs::weakly_canonical(fs::absolute(flags.track)).string();
    j["between_two_forces"] = nlohmann::json::array();
    for (const auto& c : between) j["between_two_forces"].push_back(nlohmann::json::parse(learning::BetweenForcesToJson(c)));
    j["reused_dataset"] = reused;
    j["picture"] = picture.string();
    j["picture_frame"] = query_frames[shown];
    WriteFileAtomically(flags.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", flags.json.c_str());
  }
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Drive the simulated hand to force levels the model never saw, track them with the same tracker "
                 "and score the predicted contours (network, nearest neighbour, interpolation) against the "
                 "tracked and the exact contours (Cretu et al. 2012, Figs. 11-12)");
  cmd->add_option("model", flags->model, "Model file written by `softbench train`")->required();
  cmd->add_option("--scene", flags->scene,
                  "Scene name or .json (default: the training dataset's scene, else the model's object)");
  cmd->add_option("--scenes-dir", flags->scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_option("--out", flags->out, "Compare dataset folder to write (default: out/compare_SCENE)");
  cmd->add_option("--json", flags->json, "Write the numbers as JSON to this file");
  cmd->add_option("--picture", flags->picture, "Fig. 11/12-like picture to write (default: OUT/compare.png)");
  cmd->add_option("--seed", flags->seed, "Seed of the compare run (default: the training dataset's seed + 1)");
  cmd->add_option("--frames", flags->frames, "Frames to simulate (default: the training dataset's count)")
      ->check(FiniteIn(1, 100000));
  cmd->add_option("--queries", flags->queries, "At most this many squeezing frames are queried")->capture_default_str();
  cmd->add_flag("--force", flags->force, "Replace an existing non-empty --out folder");
  cmd->add_flag("--reuse", flags->reuse,
                "Use an existing --out dataset of the same scene, seed, size, rate and length instead of simulating "
                "it again (e.g. for a second model of the same training dataset)");
  cmd->add_flag("--quiet", flags->quiet, "No progress bars");
  cmd->add_option("--track", flags->track,
                  "A track.csv of the compare run made beforehand with `softbench track` (e.g. with --reuse, by "
                  "the tracker that made the training track) instead of tracking it now");
  cmd->add_option("--contour-nodes", flags->contour_nodes,
                  "With --track: its first N nodes lie on the contour, the rest are grid nodes (default: the "
                  "model's resampling count, else all)")
      ->check(FiniteIn(1, 100000));
  cmd->callback([flags] {
    if (flags->queries < 1) throw InputError("--queries = " + std::to_string(flags->queries) + ", expected >= 1");
    if (flags->reuse && flags->force) throw InputError("--reuse and --force exclude each other");
    if (!flags->track.empty() && !flags->reuse) {
      throw InputError("--track needs --reuse (a track of a compare run that exists already)");
    }
    RunCompare(*flags);
  });
}

}  // namespace softbench::apps
