#pragma once
// The protocol behind `softbench compare` (Cretu et al. 2012, Figs. 11-12): a trained contour model
// against the simulator on grasps it never saw. The model's scene is replayed with its squeeze cycles
// moved to force levels between and beyond the trained ones and a new seed (PlanCompareRun,
// SimulateCompareRun); the run is tracked with the tracker the model was trained on, and the
// network's predicted contours are scored with the nearest-neighbour and interpolation baselines
// against the tracked nodes and the exact contours (ScoreCompareRun). Bad input throws InputError
// naming the file or option.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/output_guard.h"
#include "dataset/dataset.h"
#include "learning/comparison.h"
#include "learning/contour_model.h"
#include "learning/samples.h"
#include "learning/training_data.h"
#include "sim/scene.h"

namespace softbench::experiments {

// The force level beyond the highest trained one, as a fraction of the trained range (the paper's
// Fig. 11 also estimates a grasp outside the measured ones).
inline constexpr double kBeyondFraction = 0.15;
// A finger squeezes when its true contact force exceeds this (N); well above solver noise.
inline constexpr double kContactForceN = 0.05;
// A frame squeezes, too, when the mean finger closure exceeds this fraction of the encoder range
// above the open value.
inline constexpr double kClosureFraction = 0.25;
// A query lies outside the training inputs when it is more than this fraction of a range beyond it.
inline constexpr double kOutsideFraction = 0.1;

struct UnseenForceOptions {
  std::filesystem::path model;
  std::string scene;  // "": the training dataset's scene, else the model's object
  std::filesystem::path scenes_dir = sim::DefaultScenesDir();
  std::filesystem::path out;     // "": out/compare_SCENE
  std::optional<uint64_t> seed;  // default: the training dataset's seed + 1
  std::optional<int> frames;     // default: the training dataset's frame count
  int queries = 300;             // at most this many squeezing frames are queried
  bool force = false;            // replace an existing --out folder softbench wrote
  bool reuse = false;            // use an existing compare dataset of the same scene, seed, size, rate, length
  bool progress = true;          // progress bars on stderr
  std::filesystem::path track;   // "": track the compare run now; else a track.csv of it made beforehand
  std::optional<int> contour_nodes;  // with `track`: its leading contour nodes (default: the model's, else all)
  // Further outputs of the caller ({"--json", path}), checked with `out` not to replace any input.
  std::vector<NamedOutput> other_outputs;
};

// Step 1: the model, its training samples and the compare dataset at unseen force levels.
struct CompareRun {
  learning::ContourModel model;
  learning::TrainTestSets sets;
  sim::Scene scene;  // with the unseen cycles, the training run's size and rate, the compare length
  std::vector<double> trained_peaks_deg;
  std::vector<double> unseen_peaks_deg;
  uint64_t seed = 0;
  std::filesystem::path out;
  bool reused = false;                // the dataset was there already (--reuse)
  double simulate_seconds = 0;        // 0 when reused
  std::vector<std::string> warnings;  // for stderr ("the model was trained on scene …")
};

// How the model's node k is found among the compare track's nodes.
struct NodePairing {
  std::string method;     // "same ids", "nearest in frame 0", "resampled", …
  std::vector<int> node;  // compare-track node of model node k
  double mean_px = 0;     // mean frame-0 distance between paired nodes (0 for same ids)
  double max_px = 0;
};

// Mean errors (px) of the three predictors, in the order network, nearest neighbour, interpolation;
// NaN when no query had the reference.
using PredictorMeans = std::array<double, 3>;

// The queries that fall in one unseen force level's squeeze cycles.
struct LevelScore {
  double peak_deg = 0;
  int exact_queries = 0;
  PredictorMeans exact_mean_px{};
  int tracked_queries = 0;
  PredictorMeans tracked_mean_px{};
};

// How unseen the queries are: each query's normalised-input distance to its nearest training sample
// against the same distance for the model's held-out test samples; errors split at the test set's
// 90th percentile (near: within it, far: beyond it).
struct Coverage {
  int near_queries = 0, far_queries = 0;
  PredictorMeans near_exact_mean_px{}, far_exact_mean_px{};
  double query_median = 0, query_p90 = 0;  // NaN without queries
  double test_median = 0, test_p90 = 0;    // NaN without test samples
};

// Step 2: the scores.
struct UnseenForceReport {
  std::filesystem::path track;     // the reference track (a truth file, OUT/track.csv or the one given)
  NodePairing pairing;
  std::vector<int> query_frames;   // squeezing frames queried
  Eigen::MatrixXd raw_inputs;      // 6 × Q sensor inputs of the queries
  std::vector<std::vector<dataset::Point2>> tracked;  // per query: the paired tracked nodes (empty: lost)
  std::vector<std::vector<dataset::Point2>> exact;    // per query: the exact boundary (ExactBoundary)
  std::vector<int> on_contour;     // model nodes scored against the exact boundary
  bool has_grid_nodes = false;     // some model nodes are grid nodes (inside the outline)
  learning::ComparisonResult result;
  learning::ContourError tracker_vs_exact;  // the tracked nodes themselves against the exact boundary
  std::vector<LevelScore> levels;  // one per unseen force level
  std::array<int, learning::kInputCount> outside{};  // queries outside the training range, per input
  int outside_any = 0;
  Coverage coverage;
  std::vector<learning::BetweenForcesCheck> between;  // Fig. 11 at w = 0.25, 0.75; empty: no pair
  int shown_query = 0;             // the strongest unseen grasp (highest mean closure): the picture's
};

// Unseen force levels (proximal peak angles, deg) from the trained ones: the midpoint between each
// pair of consecutive distinct trained peaks, and kBeyondFraction of the range beyond the highest
// (of the level itself when only one level was trained).
std::vector<double> UnseenPeaks(std::vector<double> trained);

// "12.00, 15.50": angles with two decimals, for messages.
std::string JoinDegrees(const std::vector<double>& degrees);

// Frames where the fingers squeeze the object: a true contact force above kContactForceN on any
// finger, or a mean encoder closure above kClosureFraction of its range (fingertips that press on a
// sponge from above may touch it on few frames, while the encoders show every squeeze).
std::vector<int> SqueezeFrames(const std::vector<dataset::SensorSample>& sensors,
                               const std::vector<dataset::StateSample>& state);

// At most `count` of `frames`, evenly spread.
std::vector<int> Subsample(const std::vector<int>& frames, int count);

// Pairs each model node (first_model.., all when 0) with the nearest compare-track node
// (first_track..) on the first frames of both sequences (the object at rest, the hand open): the two
// trackers were started independently, so their ids need not agree, but both sets are dense on the
// same rest contour. Throws InputError when the training set is empty or the track lost frame 0.
NodePairing PairByNearest(const learning::SampleSet& trained, const dataset::Track& track, int first_model = 0,
                          int first_track = 0);

// The exact visible boundary of a frame from its exact mask: every connected region's outer
// boundary (pixel centres), largest first (geometry's RegionSize), joined into one polygon, each piece started at its pixel
// nearest the previous piece's end. When the fingers cut the object's image into pieces the tracker
// follows all of them, so the reference must too.
std::vector<dataset::Point2> ExactBoundary(const cv::Mat& mask);

// Step 1. Loads and checks the model and its training samples, builds the scene at unseen force
// levels and checks the outputs against every input. Throws InputError.
CompareRun PlanCompareRun(const UnseenForceOptions& options);
// Step 1, continued: simulates the scene into run->out, or with options.reuse takes the dataset there
// when it is of this comparison (InputError when it is another's).
void SimulateCompareRun(const UnseenForceOptions& options, CompareRun* run);

// Step 2. Tracks the compare run (or reads its truth or the given track), pairs nodes, queries the
// squeezing frames and scores the predictors. Throws InputError.
UnseenForceReport ScoreCompareRun(const CompareRun& run, const UnseenForceOptions& options);

// Fig. 11/12 of the paper: the strongest unseen grasp's frame, enlarged, with the exact contour, the
// tracked nodes, the network's estimate and the network's contour at the nearest training grasp.
// Throws InputError when the frame cannot be read.
cv::Mat DrawComparisonPicture(const CompareRun& run, const UnseenForceReport& report);

// What `compare` prints: the queries and node pairing, each predictor's mean and Hausdorff error against
// the tracked and the exact contours, the gain over nearest neighbour, the per-level means, the
// queries' coverage of the training inputs and the Fig. 11 check.
std::string ScoreTable(const CompareRun& run, const UnseenForceReport& report);

// The numbers as JSON: learning::ComparisonToJson's object plus where they come from (docs/learning.md).
nlohmann::json ToJson(const CompareRun& run, const UnseenForceReport& report, const UnseenForceOptions& options,
                      const std::filesystem::path& picture);

}  // namespace softbench::experiments
