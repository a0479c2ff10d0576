#pragma once
// Test-only synthetic recordings: a squeezed "ball" whose contour is an ellipse that depends smoothly
// on the six interaction parameters, so the network has an exact function to learn and the tests know
// the true contour for any input. Deterministic (seeded local generator, no global state).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "common/atomic_output.h"
#include "dataset/dataset.h"
#include "learning/samples.h"

namespace softbench::learning::testing {

// The true contour (K nodes) for inputs p1..p3 (counts, ~1200–1400) and f1..f3 (counts, ~150–240):
// an ellipse whose semi-axis along x shrinks as F1 presses and whose y semi-axis grows with F2 and F3,
// whose centre follows the fingers a little, with a local dent under each fingertip (at 0°, 120° and
// 240°) as deep as that finger presses. Node positions are linear in each F, smooth in everything.
inline std::vector<dataset::Point2> TrueContour(const Eigen::VectorXd& in, int nodes) {
  const double a = 60.0 - 0.15 * (in[3] - 150.0) + 0.01 * (in[0] - 1300.0);
  const double b = 40.0 + 0.06 * (in[4] - 150.0) + 0.04 * (in[5] - 150.0);
  const double cx = 160.0 + 0.02 * (in[1] - 1300.0), cy = 120.0 - 0.02 * (in[2] - 1300.0);
  constexpr double kDentWidth_rad = 0.4;
  std::vector<dataset::Point2> c(nodes);
  for (int k = 0; k < nodes; ++k) {
    const double t = 2.0 * M_PI * k / nodes;
    double dent = 0;
    for (int i = 0; i < 3; ++i) {
      double d = std::remainder(t - 2.0 * M_PI * i / 3.0, 2.0 * M_PI);
      dent += 0.1 * (in[3 + i] - 150.0) * std::exp(-d * d / (2 * kDentWidth_rad * kDentWidth_rad));
    }
    c[k] = {cx + (a - dent) * std::cos(t), cy + (b - dent) * std::sin(t)};
  }
  return c;
}

// A recording of `frames` frames with `cycles` squeeze cycles (close, squeeze, release), each finger
// to its own force level in each cycle and slightly out of step with the others (as the paper's round
// ball was probed), as sensor samples plus a track of `nodes` nodes.
struct SyntheticRecording {
  std::vector<dataset::SensorSample> sensors;
  dataset::Track track;
};

inline SyntheticRecording MakeRecording(int frames, int cycles, int nodes, uint64_t seed = 7) {
  SyntheticRecording r;
  r.track.node_count = nodes;
  uint64_t state = seed;
  auto noise = [&state] {  // small deterministic jitter in [-0.5, 0.5)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
  };
  const int period = frames / cycles;
  for (int f = 0; f < frames; ++f) {
    const int cycle = std::min(f / period, cycles - 1);
    const double phase = static_cast<double>(f - cycle * period) / period;
    dataset::SensorSample s;
    s.frame = f;
    s.time_s = f / 30.0;
    for (int i = 0; i < 3; ++i) {
      // Fingers lead or lag by 5% of a cycle, symmetrically, so the hand is most open at the boundary.
      const double closure = 0.5 - 0.5 * std::cos(2.0 * M_PI * (phase + 0.05 * (i - 1)));
      const double level = 0.5 + 0.5 * ((cycle * (7 + 4 * i) + 3 * i) % cycles) / std::max(1, cycles - 1);
      s.finger_counts[i] = 1200.0 + 200.0 * closure + 10.0 * i + 2.0 * noise();
      s.strain_counts[i] = 150.0 + 90.0 * level * closure * closure + 2.0 * noise();
    }
    r.sensors.push_back(s);
    r.track.frames.push_back({dataset::TrackStatus::kFitted, TrueContour(InputsOf(s), nodes)});
  }
  return r;
}

// Writes `r` as a dataset folder `dir` (made afresh): dataset.json of a 320x240, 30 fps recording of
// "synthetic_ball" with `intrinsics`, sensors.csv and track.csv.
inline void WriteRecordingDataset(const std::filesystem::path& dir, const SyntheticRecording& r,
                                  const dataset::CameraIntrinsics& intrinsics = {}) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  dataset::DatasetInfo info;
  info.scene = "synthetic";
  info.object = "synthetic_ball";
  info.fps = 30;
  info.width = 320;
  info.height = 240;
  info.frame_count = static_cast<int>(r.sensors.size());
  info.intrinsics = intrinsics;
  WriteFileAtomically(dir / "dataset.json", dataset::InfoToJson(info));
  WriteFileAtomically(dir / "sensors.csv", dataset::SensorsToCsv(r.sensors));
  WriteFileAtomically(dir / "track.csv", dataset::TrackToCsv(r.track));
}

// Samples with inputs drawn uniformly over the ranges, and their true contours.
inline SampleSet MakeUniformSamples(int count, int nodes, uint64_t seed = 11) {
  uint64_t state = seed;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  SampleSet set;
  set.node_count = nodes;
  set.inputs.resize(kInputCount, count);
  set.outputs.resize(2 * nodes, count);
  for (int s = 0; s < count; ++s) {
    for (int i = 0; i < 3; ++i) set.inputs(i, s) = 1200.0 + 200.0 * uniform();
    for (int i = 3; i < 6; ++i) set.inputs(i, s) = 150.0 + 90.0 * uniform();
    const auto c = TrueContour(set.inputs.col(s), nodes);
    for (int k = 0; k < nodes; ++k) {
      set.outputs(2 * k, s) = c[k].x;
      set.outputs(2 * k + 1, s) = c[k].y;
    }
    set.frames.push_back(s);
  }
  return set;
}

}  // namespace softbench::learning::testing
