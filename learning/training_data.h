#pragma once
// Reading a recording into training and test samples, the same way for `softbench train` and for
// anything that must rebuild a model's training set from its provenance (the nearest-neighbour and
// interpolation baselines of `softbench compare` need the training contours).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "dataset/dataset.h"
#include "learning/contour_model.h"
#include "learning/samples.h"

namespace softbench::learning {

enum class SplitMode {
  kRandom,  // a seeded random quarter of the samples is the test set
  kCycle,   // whole squeeze cycles are the test set (unseen grasps)
};

// "random" / "cycle"; throws InputError naming the value otherwise.
SplitMode ParseSplitMode(const std::string& name);
const char* ToString(SplitMode mode);

// The fraction of samples held out for testing (Cretu et al. 2012: 3/4 train, 1/4 test).
inline constexpr double kTestFraction = 0.25;

struct TrainTestSets {
  dataset::DatasetInfo info;  // the dataset's dataset.json
  SampleSet all;              // every usable (not lost) frame
  SampleSet train;            // all.Subset(split.train)
  SampleSet test;             // all.Subset(split.test)
  Split split;                // indices into `all`
  int lost_frames = 0;        // track frames skipped because the contour was lost
  int skipped_frames = 0;     // usable frames left out with the first skip_cycles squeeze cycles
  ContourResampling resampling;  // how `all`, `train` and `test` were resampled (kNone: tracked nodes as is)
  int track_nodes = 0;           // nodes per frame of the track (+ grid) before resampling
};

// How LoadTrainTestSets resamples the contours (learning/contour_resampling.h).
struct ResampleRequest {
  ResampleMode mode = ResampleMode::kNone;
  int points = 64;         // M resampled contour nodes
  int contour_nodes = 0;   // leading track nodes on the contour; 0: all nodes of the track file (the
                           // grid file's nodes, when given, are passed through)
};

// Exact rim markers (truth/markers.csv of a simulated dataset) as a perfect tracker: node k of every
// frame is the marker with the k-th smallest id, every frame kFitted (a marker's position is known even
// where the hand hides it). Throws InputError naming `source` when a frame's ids differ from frame 0's.
dataset::Track TrackFromMarkers(const std::vector<std::vector<dataset::LabeledPoint>>& markers,
                                const std::string& source);

// `path` as a track: a file named markers.csv or grid.csv is read as labeled points (ReadLabeledPoints)
// and converted by TrackFromMarkers, anything else is read as track.csv (ReadTrack).
dataset::Track ReadTrackOrMarkers(const std::filesystem::path& path, int frame_count,
                                  std::optional<dataset::ImageSize> image = std::nullopt);

// `track` with the nodes of `extra` appended to every frame (contour nodes, then grid points, as the
// paper's Fig. 12 network outputs them). A frame lost in either is lost. Throws InputError naming the
// sources when the frame counts differ.
dataset::Track AppendNodes(const dataset::Track& track, const dataset::Track& extra,
                           const std::string& track_source, const std::string& extra_source);

// Reads DATASET/dataset.json, DATASET/sensors.csv and `track_path` (ReadTrackOrMarkers), appends the
// points of `grid_path` when it is not empty (ReadTrackOrMarkers + AppendNodes: e.g. a simulated
// dataset's truth/grid.csv), builds the samples (BuildSamples), leaves out the frames of the first
// `skip_cycles` squeeze cycles (DetectSqueezeCycles: the object settling into the hand) and splits them.
// With a resampling request, the resampling's centre is fitted on the training split
// (MeanContourCentroid) and every sample is resampled (ResampleSamples) after the split. Throws
// InputError from the readers, BuildSamples, the splits and the resampling.
TrainTestSets LoadTrainTestSets(const std::filesystem::path& dataset_dir,
                                const std::filesystem::path& track_path, SplitMode mode,
                                uint64_t seed, double test_fraction = kTestFraction,
                                const std::filesystem::path& grid_path = {}, int skip_cycles = 0,
                                const ResampleRequest& resample = {});
// The same with a given (already fitted) resampling, applied as it is.
TrainTestSets LoadTrainTestSets(const std::filesystem::path& dataset_dir,
                                const std::filesystem::path& track_path, SplitMode mode,
                                uint64_t seed, double test_fraction,
                                const std::filesystem::path& grid_path, int skip_cycles,
                                const ContourResampling& resampling);

// The same sets a model was trained on, from its provenance (training.dataset, .track, .grid, .split,
// .seed, .skip_cycles) and its resampling.
// Throws InputError when the files are gone or have changed so that the sample counts no longer match
// the model's ("model m.json was trained on 750 samples, the dataset now gives 740").
TrainTestSets LoadTrainTestSetsOf(const ContourModel& model, const std::string& model_source);

}  // namespace softbench::learning
