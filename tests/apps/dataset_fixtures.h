#pragma once
// Small readers of what a `softbench generate` run leaves behind, and the short dataset with a perfect
// track and a tiny model several CLI tests start from.
#include <exception>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "dataset/dataset.h"
#include "tests/apps/cli_runner.h"

namespace softbench {

// Frames saved so far by a generate writing `out` (its checkpoint), 0 before the first.
inline int FramesSaved(const std::filesystem::path& out) {
  try {
    const std::filesystem::path checkpoint = AtomicOutputDir::ResumableStaging(out) / "resume.json";
    return nlohmann::json::parse(ReadFile(checkpoint)).at("frames_done").get<int>();
  } catch (const std::exception&) {
    return 0;
  }
}

// A track made of a simulated dataset's exact rim markers (a perfect tracker of material points).
inline dataset::Track TrackOfMarkers(const std::filesystem::path& ds, int frames) {
  const auto markers = dataset::ReadLabeledPoints(dataset::DatasetPaths{ds}.Markers(), frames);
  dataset::Track track;
  track.node_count = static_cast<int>(markers[0].size());
  for (const auto& frame : markers) {
    dataset::TrackFrame tf;
    for (const auto& m : frame) tf.nodes.push_back(m.p);
    track.frames.push_back(tf);
  }
  return track;
}

// `softbench generate` of a round_ball dataset of `frames` frames of 160x120 at `ds`, with a track.csv
// of its exact markers; the program's output goes to `log`. Call with ASSERT_NO_FATAL_FAILURE.
inline void GenerateWithMarkerTrack(const std::filesystem::path& ds, int frames, const std::filesystem::path& log) {
  const CliRun gen = RunSoftbench(
      "generate --scene round_ball --frames " + std::to_string(frames) + " --size 160x120 --quiet --out " + ds.string(), log);
  ASSERT_EQ(gen.exit_code, 0) << gen.output;
  WriteFileAtomically(ds / "track.csv", dataset::TrackToCsv(TrackOfMarkers(ds, frames)));
}

// A tiny model (2 hidden neurons, 3 epochs) trained on `ds`, written to `model`. Call with
// ASSERT_NO_FATAL_FAILURE.
inline void TrainTinyModel(const std::filesystem::path& ds, const std::filesystem::path& model,
                           const std::filesystem::path& log) {
  const CliRun train = RunSoftbench("train " + ds.string() + " --hidden 2 --epochs 3 --out " + model.string(), log);
  ASSERT_EQ(train.exit_code, 0) << train.output;
}

}  // namespace softbench
