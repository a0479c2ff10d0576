#include "vision/recording_export.h"

#include <cstdio>
#include <map>
#include <optional>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "common/progress_bar.h"
#include "dataset/dataset.h"
#include "dataset/image_file.h"
#include "vision/frame_source.h"

namespace softbench::vision {
namespace fs = std::filesystem;

namespace {

int FourCc(const std::string& codec) {
  static const std::map<std::string, int> kCodecs = {{"h264", cv::VideoWriter::fourcc('a', 'v', 'c', '1')},
                                                     {"mpeg4", cv::VideoWriter::fourcc('m', 'p', '4', 'v')},
                                                     {"mjpg", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')},
                                                     {"ffv1", cv::VideoWriter::fourcc('F', 'F', 'V', '1')}};
  const auto it = kCodecs.find(codec);
  if (it == kCodecs.end()) throw InputError("--codec = '" + codec + "', expected h264, mpeg4, mjpg or ffv1");
  return it->second;
}

}  // namespace

ExportSummary ExportFrames(const ExportOptions& o) {
  FrameSource source(o.dataset);
  if (source.kind() != InputKind::kDataset) throw InputError(o.dataset.string() + ": not a dataset folder (no dataset.json)");
  const dataset::DatasetInfo& info = *source.info();
  CheckOutputSparesInputs(o.out, dataset::DatasetPaths{o.dataset}.Contents(), "--out");
  if (o.format == ExportFormat::kJpegFolder && (o.jpeg_quality < 1 || o.jpeg_quality > 100)) {
    throw InputError("--quality = " + std::to_string(o.jpeg_quality) + ", expected 1..100");
  }
  ExportSummary summary;
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(info.frame_count, "export");
  cv::Mat frame;
  if (o.format == ExportFormat::kJpegFolder) {
    AtomicOutputDir folder(o.out, o.force);
    while (source.Read(&frame)) {
      const fs::path name = fs::path(dataset::FrameFileName(summary.frames)).replace_extension(".jpg");
      dataset::WriteImageFile(folder.staging() / name, frame, {cv::IMWRITE_JPEG_QUALITY, o.jpeg_quality},
                              dataset::FileWrite::kInStaging);
      ++summary.frames;
      if (bar) bar->Update(summary.frames);
    }
    folder.Commit();
    summary.codec = "jpeg";
  } else {
    const int fourcc = FourCc(o.codec);
    std::error_code ec;
    if (fs::is_directory(o.out, ec)) throw InputError(o.out.string() + ": is a folder, expected a video file name");
    // Written under a temporary name with the same extension (the container follows it), then renamed.
    const fs::path part = o.out.parent_path() / ("." + o.out.stem().string() + ".partial" + o.out.extension().string());
    cv::VideoWriter writer(part.string(), cv::CAP_FFMPEG, fourcc, info.fps, cv::Size(info.width, info.height));
    if (!writer.isOpened()) {
      fs::remove(part, ec);
      throw InputError(o.out.string() + ": FFmpeg cannot write codec " + o.codec + " into this container here");
    }
    while (source.Read(&frame)) {
      writer.write(frame);
      ++summary.frames;
      if (bar) bar->Update(summary.frames);
    }
    writer.release();
    if (!fs::is_regular_file(part, ec) || fs::file_size(part, ec) == 0) {
      fs::remove(part, ec);
      throw InputError(o.out.string() + ": the video was not written (disk full?)");
    }
    fs::rename(part, o.out);
    summary.codec = o.codec;
  }
  if (bar) bar->Finish();
  return summary;
}

}  // namespace softbench::vision
