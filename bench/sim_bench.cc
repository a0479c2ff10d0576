// Frames generated per second for each scene at 320x240: physics (and sensors) alone, with the colour
// frame, and with the colour frame plus ground truth (two segmentation passes, contour, markers).
// Not run by CI.
//   build/bench/sim_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "sim/scene.h"
#include "sim/simulator.h"

namespace softbench::sim {
namespace {

constexpr int kFrames = 60;  // two seconds of a 30 fps camera: one close of the first cycle

void RunScene(benchmark::State& state, const std::string& name, bool render, bool truth) {
  Scene scene = LoadScene(ResolveScene(name, DefaultScenesDir()));
  scene.render.width = 320;
  scene.render.height = 240;
  scene.render.frames = kFrames;
  SimulatorOptions options;
  options.render = render;
  options.ground_truth = truth;
  int frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Simulator sim(scene, 1, options);  // model compile and settling are not per-frame costs
    FrameRecord rec;
    state.ResumeTiming();
    while (sim.Next(&rec)) ++frames;
  }
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(frames / scene.render.fps, benchmark::Counter::kIsRate);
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
