#include "dataset/png_writer.h"

#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "common/content_hash.h"
#include "common/error.h"

namespace softbench::dataset {

std::string WriteDatasetPng(const std::filesystem::path& path, const cv::Mat& image, PngKind kind) {
  static const std::vector<int> kFrameParams = {cv::IMWRITE_PNG_COMPRESSION, 3};
  static const std::vector<int> kMaskParams = {cv::IMWRITE_PNG_COMPRESSION, 3, cv::IMWRITE_PNG_BILEVEL, 1};
  // Encoded in memory first: the bytes are hashed as written, and a failed write is seen (imwrite
  // would not say whether the whole file reached the disk).
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes, kind == PngKind::kMask ? kMaskParams : kFrameParams)) {
    throw InputError(path.string() + ": cannot encode image");
  }
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw InputError(path.string() + ": cannot write image");
  Sha256 h;
  h.Update(bytes.data(), bytes.size());
  return h.HexDigest();
}

}  // namespace softbench::dataset
