#include "sim/sweep.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "common/number_list.h"
#include "common/progress_bar.h"
#include "dataset/dataset.h"
#include "dataset/manifest.h"
#include "sim/dataset_writer.h"
#include "sim/mujoco_errors.h"

namespace softbench::sim {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kPlanFile = "sweep.json";
constexpr const char* kIndexFile = "index.json";
constexpr const char* kLogsFolder = "logs";  // where scripts/sweep-slurm puts the tasks' logs
constexpr size_t kMaxJobs = 100000;  // a typo (a seed count of 1e9) must not start a runaway sweep

// Folder-name-safe text: letters, digits, '.', '-' and '_' kept, anything else becomes '_'.
std::string SafeName(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return out;
}

// A non-empty list of finite numbers, refusing duplicates: each value names folders.
std::vector<double> NumberList(const JsonFields& f, const std::string& key) {
  const json& list = f.At(key);
  if (!list.is_array() || list.empty()) f.Fail(key, list, "a non-empty array of numbers");
  const std::vector<double> v = f.Get<std::vector<double>>(key);
  std::set<std::string> seen;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!seen.insert(FormatCsvNumber(v[i])).second) {
      throw InputError(f.source() + ": " + key + "[" + std::to_string(i) + "] = " + JsonForMessage(list[i]) + " is listed twice");
    }
  }
  return v;
}

// The seeds: a list of distinct integers >= 0, or {"first": A, "count": N} for A, A+1, ..., A+N-1.
std::vector<uint64_t> Seeds(const JsonFields& f) {
  const json& j = f.At("seeds");
  std::vector<uint64_t> seeds;
  if (j.is_object()) {
    const JsonFields range = f.Child("seeds");
    const uint64_t first = range.Get<uint64_t>("first");
    const auto count = static_cast<uint64_t>(range.Integer("count", 1, kMaxJobs));
    range.RejectUnknown();
    for (uint64_t i = 0; i < count; ++i) seeds.push_back(first + i);
    return seeds;
  }
  if (!j.is_array() || j.empty()) f.Fail("seeds", j, "a non-empty array of integers >= 0 or {\"first\": A, \"count\": N}");
  std::set<uint64_t> seen;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string name = "seeds[" + std::to_string(i) + "]";
    if (!j[i].is_number_unsigned()) JsonFields::Fail(f.source(), name, j[i], "an integer >= 0");
    if (!seen.insert(j[i].get<uint64_t>()).second) {
      throw InputError(f.source() + ": " + name + " = " + JsonForMessage(j[i]) + " is listed twice");
    }
    seeds.push_back(j[i].get<uint64_t>());
  }
  return seeds;
}

json JobToJson(const SweepJob& j) {
  return {{"index", j.index},
          {"name", j.name},
          {"scene", j.scene},
          {"scene_sha256", j.scene_sha256},
          {"seed", j.seed},
          {"force_level", j.force_level},
          {"lighting_drift", j.lighting_drift},
          {"frames", j.frames},
          {"width", j.width},
          {"height", j.height},
          {"fps", j.fps}};
}

SweepJob JobFromJson(const JsonFields& j) {
  SweepJob job;
  job.index = j.Get<int>("index");
  job.name = j.Get<std::string>("name");
  job.scene = j.Get<std::string>("scene");
  job.scene_sha256 = j.Get<std::string>("scene_sha256");
  job.seed = j.Get<uint64_t>("seed");
  job.force_level = j.Get<double>("force_level");
  job.lighting_drift = j.Get<double>("lighting_drift");
  job.frames = j.Get<int>("frames");
  job.width = j.Get<int>("width");
  job.height = j.Get<int>("height");
  job.fps = j.Get<double>("fps");
  return job;
}

// The plan every shard writes to DIR/sweep.json: the same bytes for the same sweep, wherever run
// (no paths in it).
std::string PlanText(const Sweep& sweep) {
  json jobs = json::array();
  for (const SweepJob& j : sweep.jobs) jobs.push_back(JobToJson(j));
  return json{{"format", "softbench-sweep"}, {"version", 1}, {"jobs", jobs}}.dump(2) + "\n";
}

std::vector<SweepJob> ReadPlan(const fs::path& dir) {
  const fs::path path = dir / kPlanFile;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw InputError("sweep folder " + dir.string() + ": no " + kPlanFile +
                     " (not written by `softbench generate --sweep`, or no shard has started yet)");
  }
  try {
    const json j = ParseJson(ReadFile(path, kMaxJsonFileBytes), path.string());
    const JsonFields plan(j, path.string());
    if (plan.Get<std::string>("format") != "softbench-sweep" || plan.Get<int>("version") != 1) throw InputError("");
    const json& list = plan.Array("jobs");
    std::vector<SweepJob> jobs;
    for (size_t i = 0; i < list.size(); ++i) {
      jobs.push_back(JobFromJson(JsonFields(list[i], path.string(), "jobs[" + std::to_string(i) + "]")));
    }
    return jobs;
  } catch (const std::exception&) {
    throw InputError(path.string() + ": not a softbench sweep plan (format softbench-sweep, version 1)");
  }
}

std::string JobCommand(const SweepJob& j) {
  return "softbench generate --scene " + j.scene + " --seed " + std::to_string(j.seed) + " --frames " +
         std::to_string(j.frames) + " --size " + std::to_string(j.width) + "x" + std::to_string(j.height) +
         " --fps " + FormatCsvNumber(j.fps) + " --lighting-drift " + FormatCsvNumber(j.lighting_drift) +
         " --force-level " + FormatCsvNumber(j.force_level);
}

// Why the dataset of `job` in `folder` is not complete, or "" when it is.
std::string IncompleteReason(const SweepJob& job, const fs::path& folder) {
  std::error_code ec;
  const fs::path staging = AtomicOutputDir::ResumableStaging(folder);
  if (fs::exists(staging, ec)) {
    std::string saved = "no frame saved yet";
    try {
      const json c = ParseJson(ReadFile(staging / "resume.json", kMaxJsonFileBytes), "resume.json");
      saved = std::to_string(JsonFields(c, "resume.json").Get<int>("frames_done")) + " of " +
              std::to_string(job.frames) + " frames saved";
    } catch (const InputError&) {
    }
    return "incomplete: interrupted or still running (" + saved + " in " + staging.filename().string() + ")";
  }
  if (!fs::exists(folder, ec)) return "missing";
  if (!fs::exists(folder / "dataset.json", ec)) return "incomplete: no dataset.json";
  try {
    const dataset::DatasetInfo info = dataset::ReadInfo(folder / "dataset.json");
    if (info.scene != job.scene || info.seed != job.seed || info.frame_count != job.frames ||
        info.width != job.width || info.height != job.height || info.fps != job.fps) {
      return "wrong dataset: dataset.json has scene " + info.scene + ", seed " + std::to_string(info.seed) + ", " +
             std::to_string(info.frame_count) + " frames, " + std::to_string(info.width) + "x" +
             std::to_string(info.height) + " (expected the job's parameters)";
    }
    const dataset::DatasetPaths paths{folder};
    dataset::ReadSensors(paths.Sensors(), job.frames);
    dataset::ReadState(paths.State(), job.frames);
    for (int f = 0; f < job.frames; ++f) {
      for (const fs::path& p : {paths.Frame(f), paths.Mask(f), paths.Silhouette(f)}) {
        if (!fs::is_regular_file(p, ec)) return "incomplete: " + fs::relative(p, folder).string() + " missing";
      }
    }
    // Present is not enough: every file must still be the one generate wrote.
    const dataset::ManifestCheck check = dataset::VerifyDataset(folder);
    if (!check.ok()) return check.Problems();
  } catch (const InputError& e) {
    return std::string("incomplete: ") + e.what();
  }
  return "";
}

}  // namespace

Sweep LoadSweep(const fs::path& file, const fs::path& scenes_dir) {
  return ParseSweep(ReadFile(file, kMaxJsonFileBytes), file, scenes_dir);
}

namespace {

// `scene` with the values the sweep sets for `job`.
Scene ApplyJob(const SweepJob& job, const Scene& scene) {
  SceneOverrides o;
  o.frames = job.frames;
  o.width = job.width;
  o.height = job.height;
  o.fps = job.fps;
  o.lighting_drift = job.lighting_drift;
  o.force_level = job.force_level;
  return o.ApplyTo(scene);
}

// What a sweep file asks for: its axes, and the render settings it overrides (unset: the scene's).
struct SweepAxes {
  std::vector<std::string> scenes;
  std::vector<uint64_t> seeds;
  std::vector<double> forces{1.0};
  std::vector<double> drifts;  // empty: each scene's own
  std::optional<int> frames, width, height;
  std::optional<double> fps;
};

SweepAxes ReadSweepAxes(const json& j, const std::string& source) {
  const JsonFields f(j, source);
  SweepAxes axes;
  const json& scenes = f.At("scenes");
  if (!scenes.is_array() || scenes.empty()) f.Fail("scenes", scenes, "a non-empty array of scene names");
  for (size_t s = 0; s < scenes.size(); ++s) {
    if (!scenes[s].is_string()) JsonFields::Fail(source, "scenes[" + std::to_string(s) + "]", scenes[s], "a scene name");
    axes.scenes.push_back(scenes[s].get<std::string>());
  }
  axes.seeds = Seeds(f);
  if (f.Has("force_levels")) axes.forces = NumberList(f, "force_levels");
  if (f.Has("lighting_drift")) axes.drifts = NumberList(f, "lighting_drift");
  if (f.Has("frames")) axes.frames = f.Get<int>("frames");  // exactly an int: get<int>() of 4294967298 gave 2 frames
  if (const json* size = f.Find("size")) {
    const auto wh = ParseWidthHeight(size->is_string() ? size->get<std::string>() : "");
    if (!wh) f.Fail("size", *size, "\"WIDTHxHEIGHT\", e.g. \"160x120\"");
    axes.width = wh->first;
    axes.height = wh->second;
  }
  if (f.Has("fps")) axes.fps = f.Get<double>("fps");
  f.RejectUnknown();
  return axes;
}

}  // namespace

Sweep ParseSweep(const std::string& text, const fs::path& file, const fs::path& scenes_dir) {
  const std::string source = "sweep " + file.string();
  const SweepAxes axes = ReadSweepAxes(ParseJson(text, source), source);
  // Expand: scenes, then force levels, lighting drifts, seeds (the innermost).
  Sweep sweep;
  sweep.file = file;
  std::set<std::string> names;
  for (size_t s = 0; s < axes.scenes.size(); ++s) {
    const std::string value = "scenes[" + std::to_string(s) + "]";
    fs::path scene_file;
    std::string scene_text;
    Scene base;
    try {
      scene_file = ResolveScene(axes.scenes[s], scenes_dir);
      scene_text = ReadFile(scene_file, kMaxJsonFileBytes);
      base = ParseScene(scene_text, scene_file.string());
    } catch (const InputError& e) {
      // The scene is one of the sweep's values: name the sweep file too.
      throw InputError(source + ": " + value + ": " + e.what());
    }
    const std::vector<double> drifts = axes.drifts.empty() ? std::vector<double>{base.lighting.drift_amplitude} : axes.drifts;
    for (double force : axes.forces) {
      for (double drift : drifts) {
        for (uint64_t seed : axes.seeds) {
          SweepJob job;
          job.index = static_cast<int>(sweep.jobs.size());
          job.scene = base.name;
          job.scene_file = scene_file;
          job.scene_sha256 = Sha256Hex(scene_text);
          job.seed = seed;
          job.force_level = force;
          job.lighting_drift = drift;
          job.frames = axes.frames.value_or(base.render.frames);
          job.width = axes.width.value_or(base.render.width);
          job.height = axes.height.value_or(base.render.height);
          job.fps = axes.fps.value_or(base.render.fps);
          job.name = SafeName(job.scene) + "_f" + FormatCsvNumber(force) + "_l" + FormatCsvNumber(drift) + "_s" +
                     std::to_string(seed);
          if (!names.insert(job.name).second) {
            throw InputError(source + ": " + value + " = \"" + axes.scenes[s] + "\" gives job " + job.name +
                             " twice (a scene listed twice?)");
          }
          // The first job of each scene and force level validates the values the sweep sets.
          if (seed == axes.seeds.front()) {
            ApplyJob(job, base).Validate(source + ", job " + job.name + " (scene " + scene_file.string() +
                                         " with the sweep's values)");
          }
          sweep.jobs.push_back(job);
          if (sweep.jobs.size() > kMaxJobs) throw InputError(source + ": more than " + std::to_string(kMaxJobs) + " jobs");
        }
      }
    }
  }
  return sweep;
}

Scene JobScene(const SweepJob& job) {
  const std::string text = ReadFile(job.scene_file, kMaxJsonFileBytes);
  if (Sha256Hex(text) != job.scene_sha256) {
    throw InputError("scene " + job.scene_file.string() + ": changed since the sweep was read");
  }
  const Scene s = ApplyJob(job, ParseScene(text, job.scene_file.string()));
  s.Validate("sweep job " + job.name);
  return s;
}

Shard ParseShard(const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("([0-9]{1,9})/([0-9]{1,9})"))) {
    throw InputError("--shard " + text + ": expected I/N, e.g. 0/4 (shard I of N, 0 <= I < N)");
  }
  Shard s{std::stoi(m[1]), std::stoi(m[2])};
  if (s.count < 1 || s.index >= s.count) {
    throw InputError("--shard " + text + ": expected 0 <= I < N (shards are numbered 0 to N-1)");
  }
  return s;
}

SweepRunSummary RunSweep(const Sweep& sweep, const SweepRunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  SweepRunSummary summary;
  std::error_code ec;

  // The sweep folder and its plan: every shard writes the same bytes, a different sweep is refused.
  if (fs::exists(o.out_dir, ec) && !fs::is_directory(o.out_dir, ec)) {
    throw InputError("--out " + o.out_dir.string() + ": exists and is not a folder");
  }
  fs::create_directories(o.out_dir, ec);
  if (ec) throw InputError("--out " + o.out_dir.string() + ": cannot create: " + ec.message());
  const std::string plan = PlanText(sweep);
  if (fs::exists(o.out_dir / kPlanFile, ec)) {
    if (ReadFile(o.out_dir / kPlanFile) != plan) {
      throw InputError("--out " + o.out_dir.string() + ": holds a different sweep (its " + kPlanFile + " differs from " +
                       sweep.file.string() + "); use another folder");
    }
  } else {
    WriteFileAtomically(o.out_dir / kPlanFile, plan);
  }

  // This shard's jobs, in order.
  std::vector<const SweepJob*> jobs;
  for (const SweepJob& j : sweep.jobs) {
    if (o.shard.Contains(j)) jobs.push_back(&j);
  }
  summary.jobs_in_shard = static_cast<int>(jobs.size());
  for (size_t k = 0; k < jobs.size(); ++k) {
    const SweepJob& job = *jobs[k];
    if (o.stop && o.stop->load()) {
      summary.interrupted = true;
      summary.interrupted_job = job.name;
      break;
    }
    GenerateOptions g;
    g.out_dir = o.out_dir / job.name;
    g.force = o.force;
    g.seed = job.seed;
    g.progress = o.progress;
    g.resume = o.resume;
    g.stop = o.stop;
    g.label = "job " + std::to_string(k + 1) + "/" + std::to_string(jobs.size()) + " " + job.name;
    try {
      const Scene scene = JobScene(job);
      g.run_id = RunId(ReadFile(job.scene_file), scene, job.seed);
      const GenerateSummary r = GenerateDataset(scene, g);
      if (r.status == GenerateStatus::kAlreadyComplete) ++summary.already_complete;
      if (r.status == GenerateStatus::kComplete) ++summary.generated;
      if (r.status == GenerateStatus::kInterrupted) {
        summary.interrupted = true;
        summary.interrupted_job = job.name;
        break;
      }
    } catch (const SimulationError& e) {
      summary.failures.push_back(job.name + ": " + e.what());
    }
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

SweepMergeReport MergeSweep(const fs::path& dir) {
  SweepMergeReport report;
  const std::vector<SweepJob> jobs = ReadPlan(dir);
  report.jobs = static_cast<int>(jobs.size());
  json index = json::array();
  std::set<std::string> names;
  ProgressBar bar(static_cast<long>(jobs.size()), "sweep-merge");  // drawn on a terminal only
  for (const SweepJob& job : jobs) {
    bar.Update(static_cast<long>(names.size()));
    names.insert(job.name);
    const fs::path folder = dir / job.name;
    const std::string reason = IncompleteReason(job, folder);
    if (!reason.empty()) {
      report.problems.push_back("job " + std::to_string(job.index) + " " + job.name + ": " + reason);
      continue;
    }
    ++report.complete;
    json entry = JobToJson(job);
    entry["folder"] = job.name;
    entry["frame_count"] = job.frames;
    entry["sha256"] = HashFolder(folder);
    entry["command"] = JobCommand(job);
    index.push_back(entry);
  }
  bar.Finish();
  // Anything else in DIR is worth a note (a job folder of an older version of the sweep?).
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n == kPlanFile || n == kIndexFile || n == kLogsFolder || names.count(n)) continue;
    if (n.size() > 9 && n.front() == '.' && n.compare(n.size() - 8, 8, ".partial") == 0 &&
        names.count(n.substr(1, n.size() - 9))) {
      continue;  // a job's staging folder: reported with the job
    }
    report.notes.push_back(e.path().string() + " is not a job of this sweep");
  }
  if (!report.problems.empty()) return report;
  report.index = dir / kIndexFile;
  WriteFileAtomically(report.index,
                      json{{"format", "softbench-sweep-index"}, {"version", 1}, {"jobs", index}}.dump(2) + "\n");
  return report;
}

}  // namespace softbench::sim
