#include "dataset/image_file.h"

#include <cstdio>
#include <string>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/error.h"

namespace softbench::dataset {

namespace {

void WriteInPlace(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw InputError(path.string() + ": cannot open for writing");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (!(std::fclose(f) == 0 && written)) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    throw InputError(path.string() + ": write failed (disk full?)");
  }
}

}  // namespace

std::string WriteImageFile(const std::filesystem::path& path, const cv::Mat& image, const std::vector<int>& params,
                           FileWrite mode) {
  std::vector<unsigned char> bytes;
  bool encoded = false;
  try {
    encoded = !image.empty() && cv::imencode(path.extension().string(), image, bytes, params);
  } catch (const cv::Exception&) {  // an extension OpenCV has no encoder for
  }
  if (!encoded) throw InputError(path.string() + ": cannot encode the image (extension .png or .jpg expected)");
  if (mode == FileWrite::kInStaging) {
    WriteInPlace(path, bytes);
  } else {
    WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
  }
  Sha256 hash;
  hash.Update(bytes.data(), bytes.size());
  return hash.HexDigest();
}

}  // namespace softbench::dataset
