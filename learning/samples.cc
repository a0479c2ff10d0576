#include "learning/samples.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::learning {

std::vector<std::string> OutputNames(int node_count) {
  std::vector<std::string> names;
  names.reserve(2 * node_count);
  for (int k = 0; k < node_count; ++k) {
    names.push_back("node " + std::to_string(k) + " x");
    names.push_back("node " + std::to_string(k) + " y");
  }
  return names;
}

SampleSet SampleSet::Subset(const std::vector<int>& indices) const {
  SampleSet out;
  out.node_count = node_count;
  out.inputs.resize(inputs.rows(), static_cast<Eigen::Index>(indices.size()));
  out.outputs.resize(outputs.rows(), static_cast<Eigen::Index>(indices.size()));
  for (size_t i = 0; i < indices.size(); ++i) {
    const int s = indices[i];
    if (s < 0 || s >= size()) {
      throw InputError("sample subset: index " + std::to_string(s) + " outside [0, " +
                       std::to_string(size()) + ")");
    }
    out.inputs.col(i) = inputs.col(s);
    out.outputs.col(i) = outputs.col(s);
    out.frames.push_back(frames[s]);
  }
  return out;
}

void SampleSet::Validate(const std::string& source) const {
  std::vector<std::string> problems;
  const auto s = static_cast<Eigen::Index>(frames.size());
  if (node_count < 1) problems.push_back("node_count = " + std::to_string(node_count) + ", expected >= 1");
  if (inputs.rows() != kInputCount) {
    problems.push_back("inputs have " + std::to_string(inputs.rows()) + " rows, expected " +
                       std::to_string(kInputCount));
  }
  if (outputs.rows() != 2 * node_count) {
    problems.push_back("outputs have " + std::to_string(outputs.rows()) + " rows, expected " +
                       std::to_string(2 * node_count));
  }
  if (inputs.cols() != s || outputs.cols() != s) {
    problems.push_back("inputs/outputs have " + std::to_string(inputs.cols()) + "/" +
                       std::to_string(outputs.cols()) + " samples, expected " + std::to_string(s));
  }
  if (problems.empty()) return;
  std::string message = source + ":";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

Eigen::VectorXd InputsOf(const dataset::SensorSample& sample) {
  Eigen::VectorXd x(kInputCount);
  x << sample.finger_counts[0], sample.finger_counts[1], sample.finger_counts[2],
      sample.strain_counts[0], sample.strain_counts[1], sample.strain_counts[2];
  return x;
}

SampleSet BuildSamples(const std::vector<dataset::SensorSample>& sensors, const dataset::Track& track,
                       const std::string& sensors_name, const std::string& track_name) {
  // Frame f of the track must be frame f of the sensors: a length mismatch means the files belong to
  // different recordings (or one was cut), and pairing them would teach the network nonsense.
  if (track.frames.size() != sensors.size()) {
    throw InputError(track_name + " has " + std::to_string(track.frames.size()) + " frames, " +
                     sensors_name + " has " + std::to_string(sensors.size()));
  }
  if (track.node_count < 1) {
    throw InputError(track_name + ": node_count = " + std::to_string(track.node_count) +
                     ", expected >= 1");
  }
  std::vector<int> used;
  for (size_t f = 0; f < track.frames.size(); ++f) {
    const dataset::TrackFrame& frame = track.frames[f];
    if (frame.status == dataset::TrackStatus::kLost) continue;
    if (static_cast<int>(frame.nodes.size()) != track.node_count) {
      throw InputError(track_name + ": frame " + std::to_string(f) + " has " +
                       std::to_string(frame.nodes.size()) + " nodes, expected " +
                       std::to_string(track.node_count));
    }
    used.push_back(static_cast<int>(f));
  }
  if (used.empty()) {
    throw InputError(track_name + ": no usable frame (all " + std::to_string(track.frames.size()) +
                     " frames are lost)");
  }
  SampleSet set;
  set.node_count = track.node_count;
  set.inputs.resize(kInputCount, static_cast<Eigen::Index>(used.size()));
  set.outputs.resize(2 * track.node_count, static_cast<Eigen::Index>(used.size()));
  for (size_t i = 0; i < used.size(); ++i) {
    const int f = used[i];
    set.inputs.col(i) = InputsOf(sensors[f]);
    for (int k = 0; k < track.node_count; ++k) {
      set.outputs(2 * k, i) = track.frames[f].nodes[k].x;
      set.outputs(2 * k + 1, i) = track.frames[f].nodes[k].y;
    }
    set.frames.push_back(f);
  }
  return set;
}

std::vector<int> DetectSqueezeCycles(const std::vector<dataset::SensorSample>& sensors) {
  const size_t n = sensors.size();
  std::vector<int> cycle(n, 0);
  if (n == 0) return cycle;

  // Closure signal: the mean of the three fingers' counts, each scaled to [0, 1] by its own range so
  // that a finger with a larger gear ratio or travel does not dominate.
  std::vector<double> closure(n, 0.0);
  int moving_fingers = 0;
  for (int i = 0; i < 3; ++i) {
    double lo = sensors[0].finger_counts[i], hi = lo;
    for (const auto& s : sensors) {
      lo = std::min(lo, s.finger_counts[i]);
      hi = std::max(hi, s.finger_counts[i]);
    }
    if (hi - lo <= 0) continue;
    ++moving_fingers;
    for (size_t f = 0; f < n; ++f) closure[f] += (sensors[f].finger_counts[i] - lo) / (hi - lo);
  }
  if (moving_fingers == 0) return cycle;
  for (double& c : closure) c /= moving_fingers;

  // Closed episodes: maximal runs above 3/4 of the range, entered from below 1/4 (hysteresis, so
  // encoder jitter near a threshold does not split one squeeze into two).
  const double lo = *std::min_element(closure.begin(), closure.end());
  const double hi = *std::max_element(closure.begin(), closure.end());
  const double enter = lo + 0.75 * (hi - lo), leave = lo + 0.25 * (hi - lo);
  std::vector<std::pair<size_t, size_t>> episodes;  // [first, last] frames above `enter`
  bool closed = false;
  for (size_t f = 0; f < n; ++f) {
    if (!closed && closure[f] >= enter) {
      closed = true;
      episodes.push_back({f, f});
    } else if (closed && closure[f] <= leave) {
      closed = false;
    }
    if (closed && closure[f] >= enter) episodes.back().second = f;
  }

  // Boundaries: the most open frame between consecutive closed episodes.
  size_t start = 0;
  for (size_t e = 0; e + 1 < episodes.size(); ++e) {
    size_t boundary = episodes[e].second + 1;
    for (size_t f = episodes[e].second + 1; f < episodes[e + 1].first; ++f) {
      if (closure[f] < closure[boundary]) boundary = f;
    }
    for (size_t f = start; f < boundary; ++f) cycle[f] = static_cast<int>(e);
    start = boundary;
  }
  for (size_t f = start; f < n; ++f) cycle[f] = episodes.empty() ? 0 : static_cast<int>(episodes.size() - 1);
  return cycle;
}

namespace {

void CheckFraction(double test_fraction) {
  if (!(test_fraction > 0 && test_fraction < 1)) {
    throw InputError("data split: test fraction = " + std::to_string(test_fraction) +
                     ", expected in (0, 1)");
  }
}

}  // namespace

Split SplitRandom(int count, double test_fraction, uint64_t seed) {
  CheckFraction(test_fraction);
  if (count < 2) {
    throw InputError("data split: " + std::to_string(count) +
                     " usable samples, expected at least 2 (one to train, one to test)");
  }
  int test_count = static_cast<int>(std::lround(test_fraction * count));
  test_count = std::clamp(test_count, 1, count - 1);
  std::vector<int> order(count);
  for (int i = 0; i < count; ++i) order[i] = i;
  SeededRandom random(seed);
  random.Shuffle(&order);
  Split split;
  split.test.assign(order.begin(), order.begin() + test_count);
  split.train.assign(order.begin() + test_count, order.end());
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.test.begin(), split.test.end());
  return split;
}

Split SplitByCycle(const std::vector<int>& cycle_of_sample, double test_fraction, uint64_t seed) {
  CheckFraction(test_fraction);
  std::map<int, int> sizes;  // cycle → sample count
  for (int c : cycle_of_sample) ++sizes[c];
  if (sizes.size() < 2) {
    throw InputError("data split by cycle: found " + std::to_string(sizes.size()) +
                     " squeeze cycle(s), expected at least 2 (use --split random)");
  }
  std::vector<int> cycles;
  for (const auto& [c, size] : sizes) cycles.push_back(c);
  SeededRandom random(seed);
  random.Shuffle(&cycles);

  // Take shuffled cycles into the test set while that brings it nearer the target size.
  const double target = test_fraction * static_cast<double>(cycle_of_sample.size());
  std::vector<int> test_cycles;
  double test_size = 0;
  for (int c : cycles) {
    if (test_cycles.size() + 1 == cycles.size()) break;  // never all cycles
    const double with = test_size + sizes[c];
    if (!test_cycles.empty() && std::abs(with - target) >= std::abs(test_size - target)) continue;
    test_cycles.push_back(c);
    test_size = with;
  }
  Split split;
  for (size_t s = 0; s < cycle_of_sample.size(); ++s) {
    const bool is_test = std::find(test_cycles.begin(), test_cycles.end(), cycle_of_sample[s]) !=
                         test_cycles.end();
    (is_test ? split.test : split.train).push_back(static_cast<int>(s));
  }
  return split;
}

}  // namespace softbench::learning
