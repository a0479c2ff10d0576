#include "dataset/image_file.h"

#include <string>

#include <opencv2/imgcodecs.hpp>

#include "common/atomic_output.h"
#include "common/error.h"

namespace softbench::dataset {

void WriteImageFile(const std::filesystem::path& path, const cv::Mat& image, const std::vector<int>& params) {
  std::vector<unsigned char> bytes;
  bool encoded = false;
  try {
    encoded = !image.empty() && cv::imencode(path.extension().string(), image, bytes, params);
  } catch (const cv::Exception&) {  // an extension OpenCV has no encoder for
  }
  if (!encoded) throw InputError(path.string() + ": cannot encode the image (extension .png or .jpg expected)");
  WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace softbench::dataset
