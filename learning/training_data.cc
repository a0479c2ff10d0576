#include "learning/training_data.h"

#include <algorithm>

#include "common/error.h"

namespace softbench::learning {

namespace fs = std::filesystem;

SplitMode ParseSplitMode(const std::string& name) {
  if (name == "random") return SplitMode::kRandom;
  if (name == "cycle") return SplitMode::kCycle;
  throw InputError("split = '" + name + "', expected 'random' or 'cycle'");
}

const char* ToString(SplitMode mode) { return mode == SplitMode::kCycle ? "cycle" : "random"; }

dataset::Track TrackFromMarkers(const std::vector<std::vector<dataset::LabeledPoint>>& markers,
                                const std::string& source) {
  dataset::Track track;
  std::vector<int> ids;
  for (size_t f = 0; f < markers.size(); ++f) {
    // Order each frame's markers by id so that node k is the same material point in every frame.
    std::vector<dataset::LabeledPoint> frame = markers[f];
    std::sort(frame.begin(), frame.end(),
              [](const dataset::LabeledPoint& a, const dataset::LabeledPoint& b) { return a.id < b.id; });
    std::vector<int> frame_ids;
    for (const auto& m : frame) frame_ids.push_back(m.id);
    if (f == 0) {
      ids = frame_ids;
      if (ids.empty()) {
        throw InputError(source + ": frame 0 has no points (expected one row per point and frame)");
      }
    } else if (frame_ids != ids) {
      throw InputError(source + ": frame " + std::to_string(f) + " has " +
                       std::to_string(frame_ids.size()) + " points with other ids than frame 0's " +
                       std::to_string(ids.size()));
    }
    dataset::TrackFrame tf;
    tf.status = dataset::TrackStatus::kFitted;
    for (const auto& m : frame) tf.nodes.push_back(m.p);
    track.frames.push_back(std::move(tf));
  }
  track.node_count = static_cast<int>(ids.size());
  return track;
}

dataset::Track ReadTrackOrMarkers(const fs::path& path, int frame_count, std::optional<dataset::ImageSize> image) {
  const std::string name = path.filename().string();
  if (name == "markers.csv" || name == "grid.csv") {
    return TrackFromMarkers(dataset::ReadLabeledPoints(path, frame_count), path.string());
  }
  return dataset::ReadTrack(path, -1, image);
}

dataset::Track AppendNodes(const dataset::Track& track, const dataset::Track& extra,
                           const std::string& track_source, const std::string& extra_source) {
  if (track.frames.size() != extra.frames.size()) {
    throw InputError(extra_source + " has " + std::to_string(extra.frames.size()) + " frames, " +
                     track_source + " has " + std::to_string(track.frames.size()));
  }
  dataset::Track out;
  out.node_count = track.node_count + extra.node_count;
  for (size_t f = 0; f < track.frames.size(); ++f) {
    dataset::TrackFrame frame;
    if (track.frames[f].status == dataset::TrackStatus::kLost ||
        extra.frames[f].status == dataset::TrackStatus::kLost) {
      frame.status = dataset::TrackStatus::kLost;
    } else {
      frame = track.frames[f];
      frame.nodes.insert(frame.nodes.end(), extra.frames[f].nodes.begin(), extra.frames[f].nodes.end());
    }
    out.frames.push_back(std::move(frame));
  }
  return out;
}

namespace {

// Both public overloads: `request` fits a resampling on the training split, `fixed` applies one.
TrainTestSets LoadSets(const fs::path& dataset_dir, const fs::path& track_path, SplitMode mode, uint64_t seed,
                       double test_fraction, const fs::path& grid_path, int skip_cycles,
                       const ResampleRequest* request, const ContourResampling* fixed) {
  // Inputs from the hand, outputs from the tracker, paired frame by frame.
  const dataset::DatasetPaths paths{dataset_dir};
  TrainTestSets sets;
  sets.info = dataset::ReadInfo(paths.Info());
  const std::vector<dataset::SensorSample> sensors =
      dataset::ReadSensors(paths.Sensors(), sets.info.frame_count);
  const dataset::ImageSize image{sets.info.width, sets.info.height};
  dataset::Track track = ReadTrackOrMarkers(track_path, sets.info.frame_count, image);
  const int track_file_nodes = track.node_count;
  if (!grid_path.empty()) {
    track = AppendNodes(track, ReadTrackOrMarkers(grid_path, sets.info.frame_count, image),
                        track_path.string(), grid_path.string());
  }
  sets.all = BuildSamples(sensors, track, paths.Sensors().string(), track_path.string());
  sets.lost_frames = static_cast<int>(track.frames.size()) - sets.all.size();
  const std::vector<int> cycle_of_frame = DetectSqueezeCycles(sensors);
  if (skip_cycles < 0) throw InputError("skip_cycles = " + std::to_string(skip_cycles) + ", expected >= 0");
  if (skip_cycles > 0) {
    std::vector<int> kept;
    for (int s = 0; s < sets.all.size(); ++s) {
      if (cycle_of_frame[sets.all.frames[s]] >= skip_cycles) kept.push_back(s);
    }
    sets.skipped_frames = sets.all.size() - static_cast<int>(kept.size());
    if (kept.size() < 2) {
      throw InputError(dataset_dir.string() + ": leaving out the first " + std::to_string(skip_cycles) +
                       " squeeze cycle(s) leaves " + std::to_string(kept.size()) + " usable frames");
    }
    sets.all = sets.all.Subset(kept);
  }

  // Split: at random, or by whole squeeze cycles found in the finger encoder signal.
  if (mode == SplitMode::kCycle) {
    std::vector<int> cycle_of_sample;
    cycle_of_sample.reserve(sets.all.frames.size());
    for (int f : sets.all.frames) cycle_of_sample.push_back(cycle_of_frame[f]);
    sets.split = SplitByCycle(cycle_of_sample, test_fraction, seed);
  } else {
    sets.split = SplitRandom(sets.all.size(), test_fraction, seed);
  }
  sets.track_nodes = sets.all.node_count;

  // Resampling: node identity from geometry (the centre from the training split only).
  if (request != nullptr && request->mode != ResampleMode::kNone) {
    ContourResampling& r = sets.resampling;
    r.mode = request->mode;
    r.points = request->points;
    r.input_nodes = sets.all.node_count;
    r.contour_nodes = request->contour_nodes > 0 ? request->contour_nodes : track_file_nodes;
    r.Validate(track_path.string());
    const dataset::Point2 centre = MeanContourCentroid(sets.all.Subset(sets.split.train), r.contour_nodes);
    r.centre_x = centre.x, r.centre_y = centre.y;
  } else if (fixed != nullptr) {
    sets.resampling = *fixed;
  }
  if (sets.resampling.enabled()) {
    if (sets.resampling.input_nodes != sets.all.node_count) {
      throw InputError(track_path.string() + " has " + std::to_string(sets.all.node_count) +
                       " nodes per frame, the resampling expects " + std::to_string(sets.resampling.input_nodes));
    }
    sets.all = ResampleSamples(sets.all, sets.resampling);
  }
  sets.train = sets.all.Subset(sets.split.train);
  sets.test = sets.all.Subset(sets.split.test);
  return sets;
}

}  // namespace

TrainTestSets LoadTrainTestSets(const fs::path& dataset_dir, const fs::path& track_path, SplitMode mode,
                                uint64_t seed, double test_fraction, const fs::path& grid_path, int skip_cycles,
                                const ResampleRequest& resample) {
  return LoadSets(dataset_dir, track_path, mode, seed, test_fraction, grid_path, skip_cycles, &resample, nullptr);
}

TrainTestSets LoadTrainTestSets(const fs::path& dataset_dir, const fs::path& track_path, SplitMode mode,
                                uint64_t seed, double test_fraction, const fs::path& grid_path, int skip_cycles,
                                const ContourResampling& resampling) {
  return LoadSets(dataset_dir, track_path, mode, seed, test_fraction, grid_path, skip_cycles, nullptr, &resampling);
}

TrainTestSets LoadTrainTestSetsOf(const ContourModel& model, const std::string& model_source) {
  const TrainingProvenance& p = model.training;
  TrainTestSets sets = LoadTrainTestSets(p.dataset, p.track, ParseSplitMode(p.split), p.seed, kTestFraction, p.grid,
                                         p.skip_cycles, model.resampling);
  if (sets.train.size() != p.train_samples || sets.test.size() != p.test_samples) {
    throw InputError("model " + model_source + " was trained on " + std::to_string(p.train_samples) +
                     " + " + std::to_string(p.test_samples) + " samples of " + p.dataset +
                     ", the dataset now gives " + std::to_string(sets.train.size()) + " + " +
                     std::to_string(sets.test.size()) + " (changed since training?)");
  }
  if (sets.all.node_count != model.node_count) {
    throw InputError("model " + model_source + " has " + std::to_string(model.node_count) +
                     " nodes, " + p.track + " has " + std::to_string(sets.all.node_count));
  }
  return sets;
}

}  // namespace softbench::learning
