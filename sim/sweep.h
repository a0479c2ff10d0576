#pragma once
// Sweeps (docs/sweeps.md): a sweep file names scenes × force levels × lighting drifts × seeds; it
// expands into an ordered list of independent generate jobs, each deterministic from its own
// parameters, split into shards (job i belongs to shard i mod N) that can run anywhere; a merge step
// checks every job's dataset and writes an index with a content hash per dataset.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace softbench::sim {

// One job: one dataset, the same as `softbench generate --scene SCENE --seed SEED --frames FRAMES
// --size WIDTHxHEIGHT --fps FPS --lighting-drift DRIFT --force-level FORCE`.
struct SweepJob {
  int index = 0;                 // position in the sweep's job list, 0-based
  std::string name;              // dataset folder name: SCENE_fFORCE_lDRIFT_sSEED
  std::string scene;             // scene name
  std::filesystem::path scene_file;  // the scene file it was read from
  std::string scene_sha256;      // SHA-256 of that file's text
  uint64_t seed = 0;
  double force_level = 1;        // script.force_scale
  double lighting_drift = 0;     // lighting.drift_amplitude
  int frames = 0;                // sequence length
  int width = 0, height = 0;     // frame size, px
  double fps = 0;                // camera rate
};

struct Sweep {
  std::filesystem::path file;  // the sweep file
  std::vector<SweepJob> jobs;  // in job order: scenes, then force levels, lighting drifts, seeds
};

// Reads a sweep file and expands it; scene names are looked up in `scenes_dir` (paths to .json files
// are relative to the working folder). Every job's scene is validated with the sweep's values. Throws
// InputError "FILE: field = value, expected ..." for a malformed file or an impossible job.
Sweep LoadSweep(const std::filesystem::path& file, const std::filesystem::path& scenes_dir);
// The same on the file's text (what LoadSweep runs after reading `file`; `file` names it in errors).
Sweep ParseSweep(const std::string& text, const std::filesystem::path& file, const std::filesystem::path& scenes_dir);

// The scene of one job: its scene file with the sweep's values (validated).
Scene JobScene(const SweepJob& job);

// A shard "I/N": jobs whose index i has i % N == I.
struct Shard {
  int index = 0;  // I, 0 <= I < N
  int count = 1;  // N >= 1
  bool Contains(const SweepJob& job) const { return job.index % count == index; }
};
// Parses "I/N"; throws InputError "--shard TEXT: ..." unless 0 <= I < N.
Shard ParseShard(const std::string& text);

struct SweepRunOptions {
  std::filesystem::path out_dir;  // the sweep folder: DIR/sweep.json and one dataset folder per job
  Shard shard;
  bool resume = false;            // skip complete jobs, continue interrupted ones
  bool force = false;             // replace existing job folders
  bool progress = true;
  const std::atomic<bool>* stop = nullptr;  // see GenerateOptions::stop
};

struct SweepRunSummary {
  int jobs_in_shard = 0;
  int generated = 0;        // jobs written (or finished) by this run
  int already_complete = 0; // resume: jobs skipped because their dataset was complete
  bool interrupted = false; // `stop` was set; the job in progress was kept for --resume
  std::string interrupted_job;
  std::vector<std::string> failures;  // "NAME: message" of jobs that failed (the others still ran)
  double seconds = 0;
};

// Runs the jobs of one shard, in order. Writes DIR/sweep.json (the expanded job list) first; a DIR
// holding a different sweep is refused (InputError). A job that fails with a simulation error is
// reported in `failures` and the shard goes on; bad input (InputError) stops it.
SweepRunSummary RunSweep(const Sweep& sweep, const SweepRunOptions& options);

struct SweepMergeReport {
  int jobs = 0;
  int complete = 0;
  std::vector<std::string> problems;  // one line per missing or incomplete job
  std::vector<std::string> notes;     // folders in DIR that are not jobs of the sweep
  std::filesystem::path index;        // DIR/index.json, written only when every job is complete
};

// Checks every job of the sweep in DIR (from DIR/sweep.json): its dataset is complete (dataset.json
// of the job's parameters, every frame and sensor row) and not still staged. When all are, writes
// DIR/index.json listing each job's parameters, folder, frame count and the SHA-256 of its folder
// (HashFolder). Throws InputError when DIR is not a sweep folder.
SweepMergeReport MergeSweep(const std::filesystem::path& dir);

}  // namespace softbench::sim
