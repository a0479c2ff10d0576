#pragma once
// Small readers of what a `softbench generate` run leaves behind, shared by the CLI tests.
#include <exception>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "dataset/dataset.h"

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

}  // namespace softbench
