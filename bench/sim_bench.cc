// Frames generated per second for each scene at 320x240: physics (and sensors) alone, with the colour
// frame, and with the colour frame plus ground truth (one segmentation pass, contour, markers).
// The render benchmarks also time each stage inside the same frames: added_pct is render (+ truth)
// over physics, the figure of issue 2's "at most 50 %" goal. Every benchmark also reports MuJoCo's
// own stage timers (collision, constraint build and projection, solver, integration; ms per frame)
// and per step the solver's iterations, contacts and constraint rows: where each scene's cost goes.
// generate/SCENE is `softbench generate` end to end (model build and settling, PNG and CSV writing on
// the second thread, into a temporary folder): registered right after the scene's simulator cases so
// that the two are measured minutes apart, not an hour. Not run by CI.
//   build/bench/sim_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "common/temporary_folder.h"
#include "sim/dataset_writer.h"
#include "sim/scene.h"
#include "sim/simulator.h"

namespace softbench::sim {
namespace {

// The default sequence (10 s of a 30 fps camera): every squeeze cycle of the shipped scenes, the
// deepest included, not only the first close. SOFTBENCH_BENCH_FRAMES sets fewer, e.g. to count
// instructions under valgrind --tool=callgrind, whose counts do not depend on the machine's load.
int BenchFrames() {
  const char* env = std::getenv("SOFTBENCH_BENCH_FRAMES");
  const int frames = env ? std::atoi(env) : 300;
  return frames > 0 ? frames : 300;
}

// MuJoCo's stages per camera frame, ms (`other_ms`: kinematics, inertia, velocity, actuation and
// acceleration together), and per step the solver's iterations, contacts and constraints.
void ReportPhysicsProfile(const PhysicsProfile& p, int frames, benchmark::State* state) {
  if (frames == 0 || p.steps == 0) return;
  const double per_frame_ms = 1e3 / frames;
  state->counters["mj_step_ms"] = p.step_s * per_frame_ms;
  state->counters["collision_ms"] = p.collision_s * per_frame_ms;
  state->counters["make_ms"] = p.make_constraints_s * per_frame_ms;
  state->counters["project_ms"] = p.project_s * per_frame_ms;
  state->counters["solver_ms"] = p.solver_s * per_frame_ms;
  state->counters["other_ms"] =
      (p.kinematics_s + p.inertia_s + p.velocity_s + p.actuation_s + p.acceleration_s) * per_frame_ms;
  state->counters["integrate_ms"] = p.integration_s() * per_frame_ms;
  state->counters["steps_per_frame"] = double(p.steps) / frames;
  state->counters["solver_iters"] = double(p.solver_iterations) / p.steps;
  state->counters["contacts"] = double(p.contacts) / p.steps;
  state->counters["constraints"] = double(p.constraints) / p.steps;
  state->counters["peak_contacts"] = p.peak_contacts;
  state->counters["peak_constraints"] = p.peak_constraints;
}

Scene BenchScene(const std::string& name) {
  Scene scene = LoadScene(ResolveScene(name, DefaultScenesDir()));
  scene.render.width = 320;
  scene.render.height = 240;
  scene.render.frames = BenchFrames();
  return scene;
}

void RunScene(benchmark::State& state, const std::string& name, bool render, bool truth) {
  const Scene scene = BenchScene(name);
  SimulatorOptions options;
  options.render = render;
  options.ground_truth = truth;
  options.profile_physics = true;
  int frames = 0;
  StageTimes total;
  PhysicsProfile physics;
  for (auto _ : state) {
    state.PauseTiming();
    Simulator sim(scene, 1, options);  // model compile and settling are not per-frame costs
    FrameRecord rec;
    state.ResumeTiming();
    while (sim.Next(&rec)) ++frames;
    total.physics_s += sim.stage_times().physics_s;
    total.render_s += sim.stage_times().render_s;
    total.truth_s += sim.stage_times().truth_s;
    physics += sim.physics_profile();
  }
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(frames / scene.render.fps, benchmark::Counter::kIsRate);
  // The stages timed inside the same frames: their ratio does not drift with the machine's speed
  // between benchmarks the way frames_per_s of separate runs can (±15 % here).
  ReportPhysicsProfile(physics, frames, &state);
  if (render) {
    state.counters["physics_ms"] = 1e3 * total.physics_s / frames;
    state.counters["render_ms"] = 1e3 * total.render_s / frames;
    state.counters["truth_ms"] = 1e3 * total.truth_s / frames;
    state.counters["added_pct"] = 100 * (total.render_s + total.truth_s) / total.physics_s;
  }
}

void RunGenerate(benchmark::State& state, const std::string& name) {
  const Scene scene = BenchScene(name);
  const TemporaryFolder scratch("softbench-bench");
  GenerateOptions options;
  options.out_dir = scratch.path() / name;
  options.force = true;
  options.progress = false;
  options.seed = 1;
  int frames = 0;
  for (auto _ : state) frames += GenerateDataset(scene, options).frames;
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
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
    benchmark::RegisterBenchmark(("generate/" + name).c_str(), [name](benchmark::State& s) { RunGenerate(s, name); })
        ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
  }
}

const int kRegistered = (RegisterAll(), 0);

}  // namespace
}  // namespace softbench::sim
