#pragma once
// A dataset's frames as a real camera recording would hand them over (issue 20): a folder of JPEG
// files, or a video file encoded with FFmpeg (through OpenCV's writer). What `track` then reads on
// this path (FrameSource on a folder or a video) can be scored against the dataset's truth with
// `eval --track`, to see what the recording path itself costs.
#include <filesystem>
#include <string>

namespace softbench::vision {

enum class ExportFormat { kJpegFolder, kVideo };

struct ExportOptions {
  std::filesystem::path dataset;  // a dataset folder (its frames/)
  ExportFormat format = ExportFormat::kJpegFolder;
  std::filesystem::path out;      // the folder (JPEG) or the video file (.mp4, .avi, .mkv) to write
  int jpeg_quality = 90;          // JPEG folder: 1..100
  std::string codec = "h264";     // video: h264 (MP4), mpeg4, mjpg, ffv1 (lossless)
  bool force = false;             // JPEG folder: replace an `out` folder softbench wrote (a video file is
                                  // replaced as any output file is, never an input)
  bool progress = true;
};

struct ExportSummary {
  int frames = 0;
  std::string codec;  // the FourCC the video was written with, or "jpeg"
};

// Writes every frame of the dataset in order: a folder of NNNNNN.jpg files, or one video at the
// dataset's frame rate, written under a temporary name and renamed into place when complete. Throws
// InputError naming the file on a missing or unreadable frame, an unknown codec, or a video the
// installed FFmpeg cannot write.
ExportSummary ExportFrames(const ExportOptions& options);

}  // namespace softbench::vision
