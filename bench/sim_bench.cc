// Frames generated per second for each scene at 320x240: physics (and sensors) alone, with the colour
// frame, and with the colour frame plus ground truth (one segmentation pass, contour, markers).
// The render benchmarks also time each stage inside the same frames: added_pct is render (+ truth)
// over physics, the figure of issue 2's "at most 50 %" goal.
// Not run by CI.
//   build/bench/sim_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "sim/scene.h"
#include "sim/simulator.h"

namespace softbench::sim {
namespace {

// The default sequence (10 s of a 30 fps camera): every squeeze cycle of the shipped scenes, the
// deepest included, not only the first close.
constexpr int kFrames = 300;

void RunScene(benchmark::State& state, const std::string& name, bool render, bool truth) {
  Scene scene = LoadScene(ResolveScene(name, DefaultScenesDir()));
  scene.render.width = 320;
  scene.render.height = 240;
  scene.render.frames = kFrames;
  SimulatorOptions options;
  options.render = render;
  options.ground_truth = truth;
  int frames = 0;
  StageTimes total;
  for (auto _ : state) {
    state.PauseTiming();
    Simulator sim(scene, 1, options);  // model compile and settling are not per-frame costs
    FrameRecord rec;
    state.ResumeTiming();
    while (sim.Next(&rec)) ++frames;
    total.physics_s += sim.stage_times().physics_s;
    total.render_s += sim.stage_times().render_s;
    total.truth_s += sim.stage_times().truth_s;
  }
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(frames / scene.render.fps, benchmark::Counter::kIsRate);
  // The stages timed inside the same frames: their ratio does not drift with the machine's speed
  // between benchmarks the way frames_per_s of separate runs can (±15 % here).
  if (render) {
    state.counters["physics_ms"] = 1e3 * total.physics_s / frames;
    state.counters["render_ms"] = 1e3 * total.render_s / frames;
    state.counters["truth_ms"] = 1e3 * total.truth_s / frames;
    state.counters["added_pct"] = 100 * (total.render_s + total.truth_s) / total.physics_s;
  }
}

void RegisterAll() {
  // llvmpipe renders on worker threads by default; one core means the calling thread only.
  setenv("LP_NUM_THREADS", "0", 0);
  for (const std::string& name : ListScenes(DefaultScenesDir())) {
    benchmark::RegisterBenchmark(("physics/" + name).c_str(), [name](benchmark::State& s) { RunScene(s, name, false, false); })
        ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
    benchmark::RegisterBenchmark(("physics+render/" + name).c_str(), [name](benchmark::State& s) { RunScene(s, name, true, false); })
        ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
    benchmark::RegisterBenchmark(("physics+render+truth/" + name).c_str(), [name](benchmark::State& s) { RunScene(s, name, true, true); })
        ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
  }
}

const int kRegistered = (RegisterAll(), 0);

}  // namespace
}  // namespace softbench::sim
