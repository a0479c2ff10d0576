#include "vision/recording_import.h"

#include <cmath>

#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/version.h"
#include "dataset/manifest.h"
#include "dataset/png_writer.h"
#include "dataset/recorded_sensors.h"

namespace softbench::vision {
namespace fs = std::filesystem;

ImportSummary ImportRecording(const ImportOptions& o) {
  if (!std::isfinite(o.fps) || o.fps <= 0) {
    throw InputError("fps = " + FormatCsvNumber(o.fps) + ", expected a finite number > 0");
  }
  // Inputs first, before anything is written.
  FrameSource source(o.input, FrameSourceOptions{o.allow_gaps});
  if (source.kind() == InputKind::kDataset) {
    throw InputError(o.input.string() + ": is a dataset already (it has a dataset.json); import takes a "
                     "video or a folder of images");
  }
  const std::vector<dataset::SensorSample> rows = dataset::ReadRecordedSensors(o.sensors, o.fps);
  auto count_mismatch = [&](int frames) {
    return InputError(o.sensors.string() + " has " + std::to_string(rows.size()) + " rows, " + o.input.string() +
                      " has " + std::to_string(frames) + " frames (one sensor row per frame, docs/dataset.md)");
  };
  if (source.kind() == InputKind::kImageFolder && source.frame_count() != static_cast<int>(rows.size())) {
    throw count_mismatch(source.frame_count());
  }

  AtomicOutputDir out(o.out, o.force);
  const dataset::DatasetPaths paths{out.staging()};
  fs::create_directories(out.staging() / "frames");
  std::string manifest;
  std::vector<dataset::SensorSample> sensors;  // the rows of the frames kept, renumbered
  ImportSummary summary;
  cv::Mat frame;
  while (source.Read(&frame)) {
    const int f = summary.frames++;
    const int row = source.source_frame();
    if (row >= static_cast<int>(rows.size())) throw count_mismatch(row + 1);
    manifest += dataset::ManifestLine("frames/" + dataset::FrameFileName(f), dataset::WriteDatasetPng(paths.Frame(f), frame, dataset::PngKind::kFrame));
    dataset::SensorSample s = rows[row];
    s.frame = f;  // time_s stays as recorded: a lost frame shows as a longer step
    sensors.push_back(s);
  }
  // The input's whole length, lost frames included, is what the CSV must match.
  int input_frames = source.source_frame() + 1;
  bool open_end = false;  // frames lost at the end, number unknown (a read error, no declared count)
  for (const FrameGap& g : source.gaps()) {
    if (g.count > 0 && g.first >= input_frames) input_frames = g.first + g.count;
    if (g.count == 0) {
      // Lost at an unknown place, the rows after it cannot be matched to frames; at the end, they can.
      if (g.first < input_frames) {
        throw InputError(o.input.string() + ": damaged video, frames lost at unknown places; the rows of " +
                         o.sensors.string() + " cannot be matched to the frames that remain");
      }
      open_end = true;
    }
  }
  if (open_end ? static_cast<int>(rows.size()) < input_frames : input_frames != static_cast<int>(rows.size())) {
    throw count_mismatch(input_frames);
  }
  summary.width = frame.cols;
  summary.height = frame.rows;
  summary.gaps = source.gaps();

  dataset::DatasetInfo info;
  fs::path name = o.input.lexically_normal();  // "rec/" names the folder rec
  if (name.filename().empty()) name = name.parent_path();
  info.scene = name.filename().string();  // a free label for a recording: where it came from
  info.object = !o.object.empty() ? o.object : name.stem().string();
  info.fps = o.fps;
  info.width = summary.width;
  info.height = summary.height;
  info.frame_count = summary.frames;
  info.has_truth = false;
  info.software_version = kSoftwareVersion;
  info.Validate(o.out.string() + "/dataset.json");
  WriteFileAtomically(paths.Sensors(), dataset::SensorsToCsv(sensors));
  WriteFileAtomically(paths.Info(), dataset::InfoToJson(info));
  manifest += dataset::ManifestLine("sensors.csv", dataset::Sha256OfFile(paths.Sensors()));
  manifest += dataset::ManifestLine("dataset.json", dataset::Sha256OfFile(paths.Info()));
  WriteFileAtomically(out.staging() / dataset::kManifestFile, manifest);
  out.Commit();
  return summary;
}

}  // namespace softbench::vision
