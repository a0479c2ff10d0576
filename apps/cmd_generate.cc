// softbench generate: simulate a scene (or one shard of a sweep) and write its dataset(s);
// softbench sweep-merge: check a sweep's datasets and index them (docs/sweeps.md).
#include <cstdio>
#include <optional>
#include <tuple>

#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "apps/stop_signal.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "sim/dataset_writer.h"
#include "sim/scene.h"
#include "sim/sweep.h"

namespace softbench::apps {

namespace {
namespace fs = std::filesystem;

struct GenerateArgs {
  std::string scene = sim::kDefaultScene;
  std::string scenes_dir = sim::DefaultScenesDir().string();
  std::string out;
  sim::SceneOverrides overrides;  // each validated with the scene (Scene::Validate)
  std::string size;
  uint64_t seed = 1;
  bool force = false;
  bool resume = false;
  std::string sweep;
  std::string shard;
  bool quiet = false;
};

// The command line again, with --resume added, for the "how to finish" message.
std::string ResumeCommand(const std::vector<std::string>& argv) {
  std::string cmd = "softbench generate";
  bool has_resume = false;
  for (const std::string& a : argv) {
    cmd += " " + a;
    has_resume |= a == "--resume";
  }
  return has_resume ? cmd : cmd + " --resume";
}

void RunOne(const GenerateArgs& a, const std::string& resume_command) {
  const fs::path scene_file = sim::ResolveScene(a.scene, a.scenes_dir);
  const std::string scene_text = ReadFile(scene_file, kMaxJsonFileBytes);
  sim::Scene scene = sim::ParseScene(scene_text, scene_file.string());
  // Command-line overrides, validated together with the scene.
  sim::SceneOverrides overrides = a.overrides;
  if (!a.size.empty()) std::tie(overrides.width, overrides.height) = ParseSizeFlag(a.size);
  scene = overrides.ApplyTo(scene);
  scene.Validate("scene " + scene.name + " with command-line options");

  sim::GenerateOptions options;
  options.out_dir = a.out.empty() ? fs::path("out") / scene.name : fs::path(a.out);
  CheckOutputSparesInputs(options.out_dir, {scene_file}, "--out");
  options.force = a.force;
  options.seed = a.seed;
  options.progress = !a.quiet;
  options.resume = a.resume;
  options.run_id = sim::RunId(scene_text, scene, a.seed);
  options.stop = &StopRequested();
  const sim::GenerateSummary summary = sim::GenerateDataset(scene, options);
  switch (summary.status) {
    case sim::GenerateStatus::kAlreadyComplete:
      std::printf("%s: complete already (%d frames of %s, seed %llu), nothing to do\n", options.out_dir.c_str(),
                  summary.frames, scene.name.c_str(), static_cast<unsigned long long>(a.seed));
      return;
    case sim::GenerateStatus::kInterrupted:
      throw Interrupted(std::to_string(summary.frames) + " of " + std::to_string(summary.total_frames) +
                            " frames saved in " + summary.staging.string() + "; no dataset written to " +
                            options.out_dir.string() + ". To finish: " + resume_command,
                        StopExitCode());
    case sim::GenerateStatus::kComplete:
      break;
  }
  if (summary.discarded_frames > 0) {
    std::fprintf(stderr, "note: discarded an interrupted run (%d frames) found in %s; --resume continues one\n",
                 summary.discarded_frames, summary.staging.c_str());
  }
  std::string resumed;
  if (summary.resumed_from > 0) resumed = ", resumed at frame " + std::to_string(summary.resumed_from);
  std::printf("wrote %d frames of %s (%dx%d, %.0f fps, seed %llu) to %s in %.1f s (%.1f frames/s%s)\n",
              summary.frames, scene.name.c_str(), scene.render.width, scene.render.height, scene.render.fps,
              static_cast<unsigned long long>(a.seed), options.out_dir.c_str(), summary.seconds,
              (summary.frames - summary.resumed_from) / std::max(summary.seconds, 1e-9), resumed.c_str());
}

void RunShard(const GenerateArgs& a, const std::string& resume_command) {
  if (a.out.empty()) throw InputError("--sweep needs --out DIR (the sweep folder)");
  const sim::Sweep sweep = sim::LoadSweep(a.sweep, a.scenes_dir);
  std::vector<fs::path> inputs = {a.sweep};
  for (const sim::SweepJob& job : sweep.jobs) inputs.push_back(job.scene_file);
  CheckOutputSparesInputs(a.out, inputs, "--out");
  sim::SweepRunOptions options;
  options.out_dir = a.out;
  options.shard = a.shard.empty() ? sim::Shard{} : sim::ParseShard(a.shard);
  options.resume = a.resume;
  options.force = a.force;
  options.progress = !a.quiet;
  options.stop = &StopRequested();
  const sim::SweepRunSummary s = sim::RunSweep(sweep, options);
  const std::string shard = std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count);
  if (s.interrupted) {
    throw Interrupted("shard " + shard + " stopped in job " + s.interrupted_job + " (" + std::to_string(s.generated) +
                          " jobs finished by this run); its saved frames are kept. To finish: " + resume_command,
                      StopExitCode());
  }
  std::printf("shard %s of %s: %d of %zu jobs; %d generated, %d complete already, %zu failed, in %.1f s -> %s\n",
              shard.c_str(), a.sweep.c_str(), s.jobs_in_shard, sweep.jobs.size(), s.generated, s.already_complete,
              s.failures.size(), s.seconds, a.out.c_str());
  if (!s.failures.empty()) {
    std::string all;
    for (const std::string& f : s.failures) all += "\n  " + f;
    throw std::runtime_error("shard " + shard + ": " + std::to_string(s.failures.size()) + " jobs failed:" + all);
  }
}

}  // namespace

void AddGenerateCommand(CLI::App& app) {
  auto a = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Simulate a scene and write a dataset (docs/dataset.md), or run one shard of a sweep (docs/sweeps.md). "
      "Ctrl-C (or SIGTERM) stops after the current frame, keeps what was written and exits with 130 (143); "
      "--resume finishes it");
  CLI::Option* scene = cmd->add_option("--scene", a->scene, "Scene name (see `softbench scenes`) or path to a scene .json")->capture_default_str();
  cmd->add_option("--scenes-dir", a->scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_option("--out", a->out, "Dataset folder to write (default: out/SCENE); with --sweep, the sweep folder");
  CLI::Option* frames = cmd->add_option("--frames", a->overrides.frames, "Sequence length in frames (default: the scene's)");
  CLI::Option* size = cmd->add_option("--size", a->size, "Frame size WIDTHxHEIGHT, up to 640x480 (default: the scene's)");
  CLI::Option* fps = cmd->add_option("--fps", a->overrides.fps, "Camera frames per second (default: the scene's)");
  CLI::Option* seed = cmd->add_option("--seed", a->seed, "Seed of sensor noise and of the per-cycle force variation")->capture_default_str();
  cmd->add_flag("--force", a->force, "Replace an existing non-empty output folder");
  cmd->add_flag("--resume", a->resume,
                "Continue an interrupted run of the same options (byte-identical to an uninterrupted one); "
                "a complete dataset of them is left as is. With --sweep: skip complete jobs, continue interrupted ones");
  CLI::Option* drift = cmd->add_option("--lighting-drift", a->overrides.lighting_drift, "Relative amplitude of a smooth lighting drift, 0..0.5");
  CLI::Option* bg = cmd->add_option("--background-change", a->overrides.background_change_s, "Time (s) at which the background colour starts to change");
  CLI::Option* noise = cmd->add_option("--sensor-noise", a->overrides.sensor_noise, "Strain-gauge noise, standard deviation in counts");
  CLI::Option* force_level = cmd->add_option("--force-level", a->overrides.force_level,
                                             "Force level: multiplies every squeeze's depth (script.force_scale, in (0, 2])");
  CLI::Option* camera = cmd->add_option("--camera-model", a->overrides.camera_model,
                                        "Camera effects on the frames (truth stays exact): ideal, flea2-like, webcam-like "
                                        "(docs/scenes.md, Camera model)");
  CLI::Option* camera_noise = cmd->add_option("--camera-noise", a->overrides.camera_noise,
                                              "Camera read noise, standard deviation in grey levels (0..64)");
  CLI::Option* camera_blur = cmd->add_option("--camera-blur", a->overrides.camera_blur, "Camera defocus blur, Gaussian sigma in px (0..10)");
  CLI::Option* camera_jpeg = cmd->add_option("--camera-jpeg", a->overrides.camera_jpeg, "Frames pass through JPEG at this quality (1..100; 0 = lossless)");
  CLI::Option* clutter = cmd->add_flag("--clutter", a->overrides.clutter,
                                       "A cloth-textured table and four distractors in the frame's corners (one of a "
                                       "colour near the object's)");
  CLI::Option* sweep = cmd->add_option("--sweep", a->sweep, "Sweep file (JSON, docs/sweeps.md): run its jobs into the --out folder");
  CLI::Option* shard = cmd->add_option("--shard", a->shard, "With --sweep: run only shard I of N (jobs i with i % N == I), e.g. 2/8");
  for (CLI::Option* o : {scene, frames, size, fps, seed, drift, bg, noise, force_level, camera, camera_noise, camera_blur,
                         camera_jpeg, clutter}) {
    sweep->excludes(o);
  }
  shard->needs(sweep);
  cmd->add_flag("--quiet", a->quiet, "No progress bar");
  cmd->callback([a, cmd] {
    // How to finish an interrupted run: the same arguments and --resume.
    std::vector<std::string> args;
    for (const CLI::Option* o : cmd->get_options()) {
      if (o->count() == 0 || o->get_name() == "--help") continue;
      if (o->get_expected_min() == 0) {
        args.push_back(o->get_name());
      } else {
        for (const std::string& v : o->results()) args.push_back(o->get_name() + " " + v);
      }
    }
    const std::string resume_command = ResumeCommand(args);
    InstallStopHandlers();
    if (a->sweep.empty()) {
      RunOne(*a, resume_command);
    } else {
      RunShard(*a, resume_command);
    }
  });
}

void AddSweepMergeCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "sweep-merge",
      "Check every job of a sweep folder (written by `generate --sweep`) and write DIR/index.json with each "
      "job's parameters, folder, frame count and SHA-256; lists missing or incomplete jobs and exits with 1 "
      "when there are any (no index is written then)");
  cmd->add_option("DIR", *dir, "The sweep folder (the --out of generate --sweep)")->required();
  cmd->callback([dir] {
    const sim::SweepMergeReport r = sim::MergeSweep(*dir);
    for (const std::string& n : r.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
    for (const std::string& p : r.problems) std::printf("%s\n", p.c_str());
    if (!r.problems.empty()) {
      throw std::runtime_error("sweep " + *dir + ": " + std::to_string(r.jobs - r.complete) + " of " +
                               std::to_string(r.jobs) +
                               " jobs missing or incomplete (listed above; rerun their shards, with --resume); "
                               "no index written");
    }
    std::printf("%s: %d of %d jobs complete; wrote %s\n", dir->c_str(), r.complete, r.jobs, r.index.c_str());
  });
}

}  // namespace softbench::apps
