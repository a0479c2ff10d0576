#pragma once
// Writing images so that a full disk or an unwritable folder is an error, never a truncated file:
// the image is encoded in memory and written through common/atomic_output.h (temporary file, rename).
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace softbench::dataset {

// Writes `image` to `path` in the format its extension names (.png, .jpg), with OpenCV's imwrite
// `params`. Throws InputError naming the file when it cannot be encoded or written; `path` is then
// left as it was.
void WriteImageFile(const std::filesystem::path& path, const cv::Mat& image, const std::vector<int>& params = {});

}  // namespace softbench::dataset
