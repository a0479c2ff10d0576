#include "experiments/learning_curve.h"

#include <algorithm>
#include <cmath>

#include <fmt/printf.h>
#include <opencv2/imgcodecs.hpp>

#include "common/csv.h"
#include "common/error.h"
#include "common/json_number.h"
#include "dataset/dataset.h"
#include "experiments/unseen_force_comparison.h"
#include "learning/comparison.h"
#include "learning/contour_metrics.h"
#include "learning/contour_model.h"
#include "learning/samples.h"
#include "learning/training_data.h"
#include "sim/dataset_writer.h"
#include "sim/interaction_script.h"

namespace softbench::experiments {
namespace fs = std::filesystem;

namespace {

constexpr double kExtrapolationFractions[] = {0.1, 0.2};  // beyond the trained range, of its width

std::vector<double> Linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? 0.5 * (a + b) : a + (b - a) * i / (n - 1));
  return v;
}

// The order the levels are squeezed in: spread in time (0, 4, 2, 6, 1, 5, 3, 7 for 8), so that a
// level's place in the run does not rise with its force (the object's history would follow it).
std::vector<int> SpreadOrder(int n) {
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  const auto reversed = [n](int i) {
    double r = 0, f = 0.5;
    for (int k = i; k > 0; k >>= 1, f /= 2) r += (k & 1) * f;
    return r + 1e-9 * i / n;
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return reversed(a) < reversed(b); });
  return order;
}

// K of `n` sorted levels, evenly spread (the middle one for K = 1, the ends from K = 2 on).
std::vector<int> ChosenLevels(int k, int n) {
  std::vector<int> chosen;
  for (int i = 0; i < k; ++i) chosen.push_back(k == 1 ? n / 2 : static_cast<int>(std::lround(double(i) * (n - 1) / (k - 1))));
  return chosen;
}

std::vector<double> PeaksOf(const sim::Scene& scene) {
  std::vector<double> peaks;
  for (const sim::CycleSpec& c : scene.script.cycles) peaks.push_back(c.peak_deg);
  return peaks;
}

double MeanPeak(const sim::Scene& scene) {
  double sum = 0;
  for (const sim::CycleSpec& c : scene.script.cycles) sum += c.peak_deg;
  return sum / scene.script.cycles.size();
}

// The scene with one cycle per peak (the timing of its first cycle), just long enough for them.
sim::Scene WithCycles(const sim::Scene& base, const std::vector<double>& peaks_deg, double spread_deg,
                      const LearningCurveOptions& o) {
  sim::Scene s = base;
  const sim::CycleSpec timing = base.script.cycles.front();
  s.script.cycles.clear();
  double seconds = 0;
  for (const double peak : peaks_deg) {
    sim::CycleSpec c = timing;
    c.peak_deg = peak;
    s.script.cycles.push_back(c);
    seconds += c.close_s + c.hold_s + c.open_s + c.rest_s;
  }
  s.hand.spread_deg = spread_deg;
  s.render.width = o.width;
  s.render.height = o.height;
  s.render.frames = static_cast<int>(std::ceil(seconds * s.render.fps));
  s.Validate("learn-curve: scene " + base.name + " with peaks " + JoinDegrees(peaks_deg) + " deg");
  return s;
}

// The runs of the protocol: their scenes, made (and validated) before anything is simulated.
struct Plan {
  sim::Scene base;
  std::vector<double> levels;  // sorted trained peaks
  std::vector<int> order;      // the training run's cycle c squeezes to levels[order[c]]
  std::vector<std::pair<std::string, sim::Scene>> runs;  // "train" first, then the test sets
};

Plan MakePlan(const LearningCurveOptions& o) {
  Plan p;
  p.base = sim::LoadScene(sim::ResolveScene(o.scene, o.scenes_dir));
  const double mean = MeanPeak(p.base);
  p.levels = Linspace(mean - o.half_range_deg, mean + o.half_range_deg, o.levels);
  p.order = SpreadOrder(o.levels);
  std::vector<double> train_peaks, between, beyond;
  for (const int i : p.order) train_peaks.push_back(p.levels[i]);
  for (size_t i = 0; i + 1 < p.levels.size(); ++i) between.push_back(0.5 * (p.levels[i] + p.levels[i + 1]));
  for (const double f : kExtrapolationFractions) beyond.push_back(p.levels.back() + f * 2 * o.half_range_deg);
  const std::vector<double> grasp = {p.levels.front(), mean, p.levels.back()};
  const double spread = p.base.hand.spread_deg;
  p.runs.emplace_back("train", WithCycles(p.base, train_peaks, spread, o));
  p.runs.emplace_back("interpolation", WithCycles(p.base, between, spread, o));
  p.runs.emplace_back("extrapolation", WithCycles(p.base, beyond, spread, o));
  p.runs.emplace_back("grasp", WithCycles(p.base, grasp, spread + o.grasp_spread_deg, o));
  return p;
}

// A simulated run as the protocol uses it.
struct Run {
  sim::Scene scene;
  learning::SampleSet samples;  // sensors and exact markers of every frame
  std::vector<int> cycle_of_sample;
  std::vector<int> query_frames;  // squeezing frames
  Eigen::MatrixXd query_inputs;
  std::vector<std::vector<dataset::Point2>> exact;  // per query: the exact visible boundary
  std::vector<std::vector<dataset::Point2>> markers;  // per query: the exact markers (the model's nodes)
  double marker_floor_px = NAN;  // the query frames' exact markers against their boundary
};

Run Simulate(const sim::Scene& scene, const fs::path& dir, const LearningCurveOptions& o) {
  sim::GenerateOptions g;
  g.out_dir = dir;
  g.seed = o.seed;
  g.progress = o.progress;
  g.label = "learn-curve " + dir.filename().string();
  sim::GenerateDataset(scene, g);
  const dataset::DatasetPaths paths{dir};
  const int frames = scene.render.frames;
  const std::vector<dataset::SensorSample> sensors = dataset::ReadSensors(paths.Sensors(), frames);
  const dataset::Track markers =
      learning::TrackFromMarkers(dataset::ReadLabeledPoints(paths.Markers(), frames), paths.Markers().string());
  Run run;
  run.scene = scene;
  run.samples = learning::BuildSamples(sensors, markers, paths.Sensors().string(), paths.Markers().string());
  for (const int f : run.samples.frames) {
    run.cycle_of_sample.push_back(sim::CycleIndexAt(scene.script, f / scene.render.fps));
  }
  run.query_frames = SqueezeFrames(sensors, dataset::ReadState(paths.State(), frames));
  run.query_inputs.resize(learning::kInputCount, static_cast<Eigen::Index>(run.query_frames.size()));
  double floor_sum = 0;
  for (size_t q = 0; q < run.query_frames.size(); ++q) {
    const int f = run.query_frames[q];
    run.query_inputs.col(static_cast<Eigen::Index>(q)) = learning::InputsOf(sensors[f]);
    const cv::Mat mask = cv::imread(paths.Mask(f).string(), cv::IMREAD_GRAYSCALE);
    if (mask.empty()) throw InputError(paths.Mask(f).string() + ": missing or unreadable mask");
    run.exact.push_back(ExactBoundary(mask));
    run.markers.push_back(markers.frames[f].nodes);
    floor_sum += learning::CompareToPolygon(markers.frames[f].nodes, run.exact.back()).mean_px;
  }
  if (!run.query_frames.empty()) run.marker_floor_px = floor_sum / run.query_frames.size();
  return run;
}

// The network trained on the training run's frames of `chosen` levels (3/4; the other 1/4 stops it).
learning::TrainOutcome TrainOn(const Run& train, const Plan& plan, const std::vector<int>& chosen,
                               const LearningCurveOptions& o, learning::SampleSet* used) {
  std::vector<int> indices;
  for (int s = 0; s < train.samples.size(); ++s) {
    const int cycle = train.cycle_of_sample[s];
    if (cycle < 0 || cycle >= static_cast<int>(plan.order.size())) continue;
    if (std::find(chosen.begin(), chosen.end(), plan.order[cycle]) != chosen.end()) indices.push_back(s);
  }
  *used = train.samples.Subset(indices);
  const learning::Split split = learning::SplitRandom(used->size(), learning::kTestFraction, o.seed);
  learning::TrainOptions options;
  options.hidden = o.hidden;
  options.seed = o.seed;
  options.scg.max_epochs = o.epochs;
  options.scg.max_test_failures = o.early_stop;
  options.min_input_span = 50;  // as `train`: an untouched gauge's noise is not spread over [0, 1]
  options.constant_policy = learning::ConstantVariablePolicy::kMapToHalf;  // K = 1: a gauge may not move
  learning::TrainOutcome outcome = TrainContourModel(used->Subset(split.train), used->Subset(split.test), options);
  *used = used->Subset(split.train);  // the baselines look up what the network learned from
  return outcome;
}

}  // namespace

void ValidateLearningCurveOptions(const LearningCurveOptions& o) {
  if (o.levels < 2 || o.levels > 16) throw InputError("--levels = " + std::to_string(o.levels) + ", expected 2..16");
  if (o.cycle_counts.empty()) throw InputError("--cycles: expected at least one count");
  for (const int k : o.cycle_counts) {
    if (k < 1 || k > o.levels) {
      throw InputError("--cycles: " + std::to_string(k) + ", expected 1.." + std::to_string(o.levels) + " (--levels)");
    }
  }
  if (!(o.half_range_deg > 0 && o.half_range_deg <= 30)) {
    throw InputError("--half-range = " + FormatCsvNumber(o.half_range_deg) + ", expected in (0, 30] deg");
  }
  MakePlan(o);  // the scene loads, and every run's peaks are valid
}

LearningCurveResult RunLearningCurve(const LearningCurveOptions& o, const fs::path& folder) {
  const Plan plan = MakePlan(o);
  const auto say = [&](const std::string& line) {
    if (o.say) o.say(line);
  };
  std::vector<Run> runs;
  for (const auto& [name, scene] : plan.runs) {
    say("simulating " + name + ": " + std::to_string(scene.script.cycles.size()) + " cycles, peaks " +
        JoinDegrees(PeaksOf(scene)) + " deg, " + std::to_string(scene.render.frames) + " frames");
    runs.push_back(Simulate(scene, folder / name, o));
  }
  LearningCurveResult result;
  result.scene = plan.base.name;
  result.trained_peaks_deg = PeaksOf(plan.runs[0].second);
  for (size_t r = 1; r < runs.size(); ++r) {
    result.test_peaks_deg.emplace_back(plan.runs[r].first, PeaksOf(runs[r].scene));
    result.marker_floor_px.emplace_back(plan.runs[r].first, runs[r].marker_floor_px);
  }
  for (const int k : o.cycle_counts) {
    learning::SampleSet used;
    const learning::TrainOutcome outcome = TrainOn(runs[0], plan, ChosenLevels(k, o.levels), o, &used);
    say("K = " + std::to_string(k) + ": trained on " + std::to_string(used.size()) + " frames, " +
        std::to_string(outcome.scg.epochs) + " epochs");
    for (size_t r = 1; r < runs.size(); ++r) {
      CurvePoint point;
      point.cycles = k;
      point.test_set = plan.runs[r].first;
      point.queries = static_cast<int>(runs[r].query_frames.size());
      point.train_mse = outcome.scg.train_error;
      if (point.queries > 0) {
        // The markers are picked on each run's rest pose: the same material points only where the hand
        // (and so the settled object) is the same, which the changed grasp is not.
        const bool same_markers = plan.runs[r].first != "grasp" && runs[r].samples.node_count == used.node_count;
        const learning::ComparisonResult c = learning::CompareWithBaselines(
            outcome.model, used, runs[r].query_inputs, same_markers ? runs[r].markers : decltype(runs[r].markers){},
            runs[r].exact);
        point.exact_mean_px = {c.network.exact.mean_px, c.nearest_neighbour.exact.mean_px, c.interpolation.exact.mean_px,
                               c.ridge.exact.mean_px};
        point.marker_mean_px.fill(NAN);
        if (same_markers) {
          point.marker_mean_px = {c.network.tracked.mean_px, c.nearest_neighbour.tracked.mean_px,
                                  c.interpolation.tracked.mean_px, c.ridge.tracked.mean_px};
        }
      } else {
        point.exact_mean_px.fill(NAN);
        point.marker_mean_px.fill(NAN);
      }
      result.points.push_back(point);
    }
  }
  return result;
}

nlohmann::json LearningCurveToJson(const LearningCurveResult& r) {
  nlohmann::json j;
  j["scene"] = r.scene;
  j["trained_peaks_deg"] = r.trained_peaks_deg;
  for (const auto& [name, peaks] : r.test_peaks_deg) j["test_peaks_deg"][name] = peaks;
  for (const auto& [name, px] : r.marker_floor_px) j["marker_floor_px"][name] = NumberOrNull(px);
  j["points"] = nlohmann::json::array();
  for (const CurvePoint& p : r.points) {
    nlohmann::json e = {{"cycles", p.cycles}, {"test_set", p.test_set}, {"queries", p.queries},
                        {"network_train_mse", NumberOrNull(p.train_mse)}};
    for (size_t i = 0; i < kCurvePredictors.size(); ++i) {
      e["exact_mean_px"][kCurvePredictors[i]] = NumberOrNull(p.exact_mean_px[i]);
      e["marker_mean_px"][kCurvePredictors[i]] = NumberOrNull(p.marker_mean_px[i]);
    }
    j["points"].push_back(e);
  }
  return j;
}

namespace {

double FloorOf(const LearningCurveResult& r, const std::string& set) {
  for (const auto& [name, px] : r.marker_floor_px) {
    if (name == set) return px;
  }
  return NAN;
}

}  // namespace

std::vector<PlotJob> LearningCurvePlots(const LearningCurveResult& r, const fs::path& folder) {
  static const char* const kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd"};
  std::vector<PlotJob> jobs;
  for (const auto& [set, peaks] : r.test_peaks_deg) {
    PlotJob job;
    job.plot.title = r.scene + ": prediction error on the " + set + " set against training cycles K";
    job.plot.x_label = "training cycles K";
    job.plot.y_label = "mean distance to the exact boundary (px)";
    job.plot.height_px = 420;
    for (size_t i = 0; i < kCurvePredictors.size(); ++i) {
      PlotSeries s;
      s.title = kCurvePredictors[i];
      s.style = "linespoints";
      s.color = kColors[i];
      for (const CurvePoint& p : r.points) {
        if (p.test_set != set) continue;
        s.x.push_back(p.cycles);
        s.y.push_back(p.exact_mean_px[i]);
      }
      job.plot.series.push_back(s);
    }
    // The floor: the exact markers themselves against the boundary (a model of markers cannot do better).
    PlotSeries floor;
    floor.title = "exact markers (floor)";
    floor.style = "lines";
    floor.color = "#7f7f7f";
    const double floor_px = FloorOf(r, set);
    for (const CurvePoint& p : r.points) {
      if (p.test_set != set) continue;
      floor.x.push_back(p.cycles);
      floor.y.push_back(floor_px);
    }
    job.plot.series.push_back(floor);
    job.png = folder / ("learn_curve_" + set + ".png");
    jobs.push_back(job);
  }
  return jobs;
}

std::string LearningCurveTable(const LearningCurveResult& r) {
  std::string text = "mean px against the exact boundary | against the exact markers (node to node)\n";
  text += fmt::sprintf("%-4s %-14s %7s %8s %8s %8s %8s %8s | %8s %8s %8s %8s %8s\n", "K", "test set", "queries",
                       "network", "NN", "interp", "ridge", "NN gain", "network", "NN", "interp", "ridge", "NN gain");
  for (const CurvePoint& p : r.points) {
    const auto& e = p.exact_mean_px;
    const auto& m = p.marker_mean_px;
    text += fmt::sprintf("%-4d %-14s %7d %8.3f %8.3f %8.3f %8.3f %+7.1f%% | %8.3f %8.3f %8.3f %8.3f %+7.1f%%\n",
                         p.cycles, p.test_set.c_str(), p.queries, e[0], e[1], e[2], e[3], 100 * (1 - e[0] / e[1]),
                         m[0], m[1], m[2], m[3], 100 * (1 - m[0] / m[1]));
  }
  for (const auto& [set, px] : r.marker_floor_px) {
    text += fmt::sprintf("exact markers against the %s set's boundary (the floor of any marker model): %.3f px\n",
                         set.c_str(), px);
  }
  return text;
}

}  // namespace softbench::experiments
