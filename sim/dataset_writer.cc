#include "sim/dataset_writer.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "common/atomic_output.h"
#include "common/background_consumer.h"
#include "common/content_hash.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "common/progress_bar.h"
#include "dataset/dataset.h"
#include "dataset/manifest.h"
#include "dataset/png_writer.h"
#include "sim/mujoco_errors.h"
#include "sim/simulator.h"

namespace softbench::sim {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kCheckpointFile = "resume.json";  // inside the staging folder only

// One CSV line of numbers, with its newline.
std::string FormatRow(std::initializer_list<double> values) {
  std::string line;
  for (double v : values) {
    if (!line.empty()) line += ',';
    line += FormatCsvNumber(v);
  }
  return line + '\n';
}

// CSV rows appended as frames arrive, so memory stays flat in the sequence length. Counts the bytes it
// wrote, so a checkpoint can record where each frame ends.
class CsvStream {
 public:
  // A new file with its header.
  CsvStream(const fs::path& path, const std::string& header) : path_(path), out_(path, std::ios::binary) {
    if (!out_) throw InputError(path.string() + ": cannot open for writing");
    if (!header.empty()) Line(header + '\n');  // the manifest has none
  }
  // An existing file cut to its first `bytes` bytes (a checkpoint), to be continued.
  CsvStream(const fs::path& path, uintmax_t bytes) : path_(path) {
    std::error_code ec;
    if (fs::file_size(path, ec) < bytes || ec) {
      throw InputError(path.string() + ": shorter than its checkpoint (" + std::to_string(bytes) + " bytes)");
    }
    fs::resize_file(path, bytes, ec);
    if (ec) throw InputError(path.string() + ": cannot truncate: " + ec.message());
    out_.open(path, std::ios::binary | std::ios::app);
    if (!out_) throw InputError(path.string() + ": cannot open for writing");
    bytes_ = bytes;
  }
  void Row(std::initializer_list<double> values) { Line(FormatRow(values)); }
  // One formatted line, with its newline.
  void Line(const std::string& text) {
    out_ << text;
    bytes_ += text.size();
  }
  // Pushes the rows to the file and returns its length.
  uintmax_t Flush() {
    out_.flush();
    if (!out_) throw InputError(path_.string() + ": write failed");
    return bytes_;
  }
  void Close() {
    out_.close();
    if (!out_) throw InputError(path_.string() + ": write failed");
  }

 private:
  fs::path path_;
  std::ofstream out_;
  uintmax_t bytes_ = 0;
};

std::string SensorRow(const dataset::SensorSample& s) {
  return FormatRow({double(s.frame), s.time_s, s.finger_counts[0], s.finger_counts[1], s.finger_counts[2],
                    s.spread_counts, s.strain_counts[0], s.strain_counts[1], s.strain_counts[2]});
}

// The streamed CSV files of a dataset, relative to its root, with their headers.
const std::vector<std::pair<std::string, std::string>>& StreamedCsvs() {
  static const std::vector<std::pair<std::string, std::string>> kFiles = {
      {"sensors.csv", "frame,time_s,p1,p2,p3,spread,f1,f2,f3"},
      {"truth/contours.csv", "frame,x,y"},
      {"truth/markers.csv", "frame,id,x,y,visible,on_outline"},
      {"truth/grid.csv", "frame,id,x,y,visible"},
  };
  return kFiles;
}

// What a checkpoint records about the run, to refuse continuing a different one.
json RunDescription(const Scene& scene, const GenerateOptions& o) {
  return {{"run_id", o.run_id},           {"scene", scene.name},          {"seed", o.seed},
          {"frames", scene.render.frames}, {"width", scene.render.width}, {"height", scene.render.height},
          {"fps", scene.render.fps}};
}

std::string Describe(const json& run) {
  // The checkpoint's copy was read from a file: any field may be missing or of another type (value()
  // threw nlohmann's type_error on a scene that was not a string, or a run that was not an object).
  const auto field = [&run](const char* key) -> const json* {
    return run.is_object() && run.contains(key) ? &run.at(key) : nullptr;
  };
  const auto number = [&](const char* key) { return field(key) ? JsonForMessage(*field(key)) : std::string("null"); };
  const json* scene = field("scene");
  const std::string scene_text = !scene ? "?" : scene->is_string() ? scene->get<std::string>() : JsonForMessage(*scene);
  return "scene " + scene_text + ", seed " + number("seed") + ", " + number("frames") + " frames, " + number("width") +
         "x" + number("height") + " at " + number("fps") + " fps";
}

// A staging folder's checkpoint: the run it belongs to, frames done, where each CSV ends after them.
struct Checkpoint {
  json run;
  int frames_done = 0;
  std::map<std::string, uintmax_t> bytes;
};

// Reads the checkpoint of a staging folder; nullopt when there is none or it is unreadable (a run
// killed before its first frame was saved has nothing to continue).
std::optional<Checkpoint> ReadCheckpoint(const fs::path& staging) {
  std::error_code ec;
  if (!fs::exists(staging / kCheckpointFile, ec)) return std::nullopt;
  try {
    const json j = ParseJson(ReadFile(staging / kCheckpointFile, kMaxJsonFileBytes), kCheckpointFile);
    const JsonFields f(j, kCheckpointFile);
    Checkpoint c;
    c.run = f.At("run");
    c.frames_done = f.Get<int>("frames_done");
    const JsonFields bytes = f.Child("bytes");
    for (const auto& [file, header] : StreamedCsvs()) c.bytes[file] = bytes.Get<uintmax_t>(file);
    c.bytes[dataset::kManifestFile] = bytes.Get<uintmax_t>(dataset::kManifestFile);
    return c;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// With --resume and no staging folder: is `out` a complete dataset of this run?
bool IsCompleteDatasetOf(const fs::path& out, const Scene& scene, const GenerateOptions& o) {
  std::error_code ec;
  if (!fs::exists(out / "dataset.json", ec)) return false;
  const dataset::DatasetInfo info = dataset::ReadInfo(out / "dataset.json");
  std::string diff;
  auto check = [&](const char* field, const std::string& have, const std::string& want) {
    if (have != want) diff += std::string(diff.empty() ? "" : ", ") + field + " " + have + " (asked " + want + ")";
  };
  check("scene", info.scene, scene.name);
  check("seed", std::to_string(info.seed), std::to_string(o.seed));
  check("frame_count", std::to_string(info.frame_count), std::to_string(scene.render.frames));
  check("size", std::to_string(info.width) + "x" + std::to_string(info.height),
        std::to_string(scene.render.width) + "x" + std::to_string(scene.render.height));
  check("fps", FormatCsvNumber(info.fps), FormatCsvNumber(scene.render.fps));
  if (!diff.empty()) {
    throw InputError("--resume: " + out.string() + " holds a complete dataset of other inputs (" + diff +
                     "); use --force to replace it");
  }
  return true;
}

// --resume: the frames an interrupted run saved must still be the ones it wrote (a frame deleted or
// damaged since would otherwise end up missing from a "complete" dataset).
void CheckSavedFrames(const AtomicOutputDir& out, const Checkpoint& checkpoint) {
  const fs::path path = out.staging() / dataset::kManifestFile;
  std::string text = ReadFile(path);
  const uintmax_t bytes = checkpoint.bytes.at(dataset::kManifestFile);
  if (text.size() < bytes) {
    throw InputError("--resume: " + path.string() + ": shorter than its checkpoint (" + std::to_string(bytes) +
                     " bytes); the interrupted run was removed, rerun without --resume");
  }
  text.resize(bytes);
  const std::vector<dataset::ManifestEntry> entries = dataset::ParseManifest(text, path.string());
  dataset::ManifestCheck check = dataset::CheckEntries(out.staging(), entries);
  const size_t expected = 3 * static_cast<size_t>(checkpoint.frames_done);
  if (entries.size() != expected) {
    check.missing.push_back(std::to_string(expected - std::min(expected, entries.size())) +
                            " frame images not in the manifest");
  }
  if (!check.ok()) {
    throw InputError("--resume: " + out.staging().string() + ": the saved frames are not as written (" +
                     check.Problems() + "); the interrupted run was removed, rerun without --resume");
  }
}

// --resume without a staging folder: true when `out_dir` already holds this run's complete dataset.
// A non-empty folder that is neither a dataset nor has an interrupted run beside it cannot be resumed.
bool ResumeFindsCompleteDataset(const Scene& scene, const GenerateOptions& options, const fs::path& staging_path) {
  std::error_code ec;
  if (!options.resume || fs::exists(staging_path, ec)) return false;
  if (IsCompleteDatasetOf(options.out_dir, scene, options)) return true;
  if (fs::is_directory(options.out_dir, ec) && !fs::is_empty(options.out_dir, ec) && !options.force) {
    throw InputError("--resume: output folder " + options.out_dir.string() +
                     " is not empty and there is no dataset or interrupted run to resume in it (use --force "
                     "to replace it)");
  }
  return false;
}

// A staging folder left by an interrupted run: continue it (resume, same inputs) or start over. Returns
// the checkpoint to continue from; `discarded_frames` gets the frames of a run started over.
std::optional<Checkpoint> TakeOverStaging(AtomicOutputDir* out, const json& run, bool resume, int* discarded_frames) {
  std::optional<Checkpoint> checkpoint;
  if (!out->found_existing()) return checkpoint;
  checkpoint = ReadCheckpoint(out->staging());
  if (checkpoint && resume && checkpoint->run != run) {
    out->Keep();  // someone else's interrupted run stays where it is
    throw InputError("--resume: " + out->staging().string() + " holds an interrupted run of other inputs (" +
                     Describe(checkpoint->run) + "; asked " + Describe(run) +
                     "): rerun with the same options, or without --resume to start over");
  }
  if (!resume || !checkpoint) {
    *discarded_frames = checkpoint ? checkpoint->frames_done : 0;
    checkpoint.reset();
    out->ClearStaging();
  }
  return checkpoint;
}

// The files a run streams into the staging folder, frame by frame.
struct DatasetStreams {
  std::vector<std::unique_ptr<CsvStream>> csv;  // in StreamedCsvs() order: sensors, contours, markers, grid
  CsvStream manifest;                           // each frame's three images as they are written
};

// Creates the image folders and opens the streams: new files, or (`checkpoint`) the interrupted run's
// cut back to where its checkpoint says they end, once its saved frames are checked.
DatasetStreams OpenStreams(const AtomicOutputDir& out, const Checkpoint* checkpoint) {
  for (const char* dir : {"frames", "truth/mask", "truth/silhouette"}) fs::create_directories(out.staging() / dir);
  std::vector<std::unique_ptr<CsvStream>> csv;
  for (const auto& [file, header] : StreamedCsvs()) {
    csv.push_back(checkpoint ? std::make_unique<CsvStream>(out.staging() / file, checkpoint->bytes.at(file))
                             : std::make_unique<CsvStream>(out.staging() / file, header));
  }
  // The manifest streams like the CSVs; it is checked before it is cut.
  const fs::path manifest_path = out.staging() / dataset::kManifestFile;
  if (checkpoint) CheckSavedFrames(out, *checkpoint);
  return {std::move(csv), checkpoint ? CsvStream(manifest_path, checkpoint->bytes.at(dataset::kManifestFile))
                                     : CsvStream(manifest_path, "")};
}

// Resume: replay the saved frames' physics without rendering (the sensor noise draws too) and check
// that it reproduces the saved sensor rows. Returns false when `stopped` asks to stop first.
bool ReplaySavedFrames(int first_frame, const AtomicOutputDir& out, const std::function<bool()>& stopped,
                       Simulator* sim, FrameRecord* rec, std::vector<dataset::StateSample>* states) {
  std::string replayed = StreamedCsvs()[0].second + '\n';
  for (int f = 0; f < first_frame; ++f) {
    if (stopped()) return false;
    if (!sim->Replay(rec)) throw SimulationError(out.staging().string() + ": checkpoint beyond the last frame");
    replayed += SensorRow(rec->sensors);
    states->push_back(rec->state);
  }
  if (replayed != ReadFile(dataset::DatasetPaths{out.staging()}.Sensors())) {
    // Not continuable by this build (another softbench version?): the staging folder goes.
    throw SimulationError(out.staging().string() + ": replaying the " + std::to_string(first_frame) +
                          " saved frames did not reproduce their sensors.csv rows (written by another "
                          "softbench build?); the interrupted run was removed, rerun without --resume");
  }
  return true;
}

// One frame's three images, each with its manifest line, and its rows of the streamed CSVs.
void WriteFrameFiles(const FrameRecord& rec, const dataset::DatasetPaths& paths, DatasetStreams* streams) {
  const int f = rec.frame;
  const std::string name = dataset::FrameFileName(f);
  using dataset::PngKind;
  CsvStream& manifest = streams->manifest;
  manifest.Line(dataset::ManifestLine("frames/" + name, WriteDatasetPng(paths.Frame(f), rec.image, PngKind::kFrame)));
  manifest.Line(dataset::ManifestLine("truth/mask/" + name, WriteDatasetPng(paths.Mask(f), rec.mask, PngKind::kMask)));
  manifest.Line(dataset::ManifestLine("truth/silhouette/" + name,
                                      WriteDatasetPng(paths.Silhouette(f), rec.silhouette, PngKind::kMask)));
  CsvStream& sensors = *streams->csv[0];
  CsvStream& contours = *streams->csv[1];
  CsvStream& markers = *streams->csv[2];
  CsvStream& grid = *streams->csv[3];
  sensors.Line(SensorRow(rec.sensors));
  for (const dataset::Point2& p : rec.contour) contours.Row({double(f), p.x, p.y});
  for (const dataset::LabeledPoint& m : rec.markers) {
    markers.Row({double(f), double(m.id), m.p.x, m.p.y, m.visible ? 1.0 : 0.0, m.on_outline ? 1.0 : 0.0});
  }
  for (const dataset::LabeledPoint& g : rec.grid) grid.Row({double(f), double(g.id), g.p.x, g.p.y, g.visible ? 1.0 : 0.0});
}

// Checkpoint: the frames before `frames_done` have their images written and their rows flushed;
// record where the CSVs end.
void WriteCheckpoint(const fs::path& staging, const json& run, int frames_done, DatasetStreams* streams) {
  json bytes;
  for (size_t i = 0; i < streams->csv.size(); ++i) bytes[StreamedCsvs()[i].first] = streams->csv[i]->Flush();
  bytes[dataset::kManifestFile] = streams->manifest.Flush();
  WriteFileAtomically(staging / kCheckpointFile,
                      json{{"run", run}, {"frames_done", frames_done}, {"bytes", bytes}}.dump() + "\n");
}

// After the last frame: the state file, dataset.json and the manifest's last lines, then the commit.
void CompleteDataset(const Simulator& sim, uint64_t seed, const std::vector<dataset::StateSample>& states,
                     DatasetStreams* streams, AtomicOutputDir* out) {
  const dataset::DatasetPaths paths{out->staging()};
  for (auto& c : streams->csv) c->Close();
  WriteFileAtomically(paths.State(), dataset::StateToCsv(states));
  dataset::DatasetInfo info = sim.Info();
  info.seed = seed;
  // The checkpoint goes, then dataset.json and the manifest's last lines (the staging folder becomes
  // the dataset only at Commit, so a run killed before it is never taken for a complete one).
  std::error_code ec;
  fs::remove(out->staging() / kCheckpointFile, ec);
  WriteFileAtomically(paths.Info(), dataset::InfoToJson(info));
  CsvStream& manifest = streams->manifest;
  for (const auto& [file, header] : StreamedCsvs()) {
    manifest.Line(dataset::ManifestLine(file, dataset::Sha256OfFile(out->staging() / file)));
  }
  manifest.Line(dataset::ManifestLine("truth/state.csv", dataset::Sha256OfFile(paths.State())));
  manifest.Line(dataset::ManifestLine("dataset.json", dataset::Sha256OfFile(paths.Info())));
  manifest.Close();
  out->Commit();
}

}  // namespace

std::string RunId(const std::string& scene_file_text, const Scene& s, uint64_t seed) {
  const json overridable = {{"frames", s.render.frames},
                            {"width", s.render.width},
                            {"height", s.render.height},
                            {"fps", s.render.fps},
                            {"lighting_drift", s.lighting.drift_amplitude},
                            {"background_change", s.background.change},
                            {"background_change_start_s", s.background.change_start_s},
                            {"strain_noise_counts", s.sensors.strain_noise_counts},
                            {"force_scale", s.script.force_scale},
                            {"seed", seed}};
  // Only a non-ideal camera model enters the id, so that runs without one keep theirs.
  const std::string camera = CameraModelSummary(s.camera_model);
  // The same for clutter (generate --clutter).
  std::string clutter;
  if (s.background.texture != "plain" || !s.background.distractors.empty()) {
    json d = json::array();
    for (const DistractorSpec& x : s.background.distractors) {
      d.push_back({x.shape, x.color, x.position_m, x.size_m});
    }
    clutter = json{{"texture", s.background.texture}, {"distractors", d}}.dump();
  }
  return Sha256Hex(scene_file_text + '\0' + overridable.dump() + (camera.empty() ? "" : '\0' + camera) +
                   (clutter.empty() ? "" : '\0' + clutter));
}

GenerateSummary GenerateDataset(const Scene& scene, const GenerateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GenerateSummary summary;
  summary.total_frames = scene.render.frames;
  const fs::path staging_path = AtomicOutputDir::ResumableStaging(options.out_dir);

  // Resuming a run that already finished: nothing to do.
  if (ResumeFindsCompleteDataset(scene, options, staging_path)) {
    summary.status = GenerateStatus::kAlreadyComplete;
    summary.frames = scene.render.frames;
    return summary;
  }
  AtomicOutputDir out(options.out_dir, options.force, StagingMode::kResumable);
  summary.staging = out.staging();
  const json run = RunDescription(scene, options);
  const std::optional<Checkpoint> checkpoint = TakeOverStaging(&out, run, options.resume, &summary.discarded_frames);
  const int first_frame = checkpoint ? checkpoint->frames_done : 0;
  summary.resumed_from = first_frame;

  Simulator sim(scene, options.seed);
  const dataset::DatasetPaths paths{out.staging()};
  DatasetStreams streams = OpenStreams(out, checkpoint ? &*checkpoint : nullptr);
  std::vector<dataset::StateSample> states;
  states.reserve(scene.render.frames);
  const std::function<bool()> stopped = [&] { return options.stop && options.stop->load(); };
  auto interrupted = [&](int frames_saved) {
    out.Keep();
    summary.status = GenerateStatus::kInterrupted;
    summary.frames = frames_saved;
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
  };

  // Resume: carry on from the first unsaved frame once the saved ones replay as they were.
  FrameRecord rec;
  if (first_frame > 0 && !ReplaySavedFrames(first_frame, out, stopped, &sim, &rec, &states)) {
    return interrupted(first_frame);
  }

  // Frames are encoded, hashed and written on a second thread while this one simulates and renders
  // the next (its OpenGL context belongs to this thread). The writer alone touches the files, in frame
  // order, so the bytes are those of a one-thread run; a frame counts as saved once its checkpoint is.
  ProgressBar bar(scene.render.frames, options.label.empty() ? "generate " + scene.name : options.label);
  int frames_saved = first_frame;
  auto write_frame = [&](FrameRecord& rec) {
    WriteFrameFiles(rec, paths, &streams);
    states.push_back(rec.state);
    WriteCheckpoint(out.staging(), run, rec.frame + 1, &streams);
    frames_saved = rec.frame + 1;
    if (options.progress) bar.Update(frames_saved);
  };
  {
    // A few frames in flight hide the writer's jitter; memory stays a few frames' worth.
    constexpr int kFramesInFlight = 4;
    BackgroundConsumer<FrameRecord> writer(write_frame, kFramesInFlight);
    while (sim.Next(&rec)) {
      writer.Push(std::move(rec));
      rec = FrameRecord();
      if (stopped()) break;  // after the frame in progress
    }
    writer.Finish();  // every simulated frame is written (or the writer's error is thrown here)
  }
  if (frames_saved < scene.render.frames) return interrupted(frames_saved);
  if (options.progress) bar.Finish();
  CompleteDataset(sim, options.seed, states, &streams, &out);

  summary.frames = scene.render.frames;
  summary.rest_width_px = sim.RestWidthPx();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace softbench::sim
