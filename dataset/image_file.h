#pragma once
// Writing images so that a full disk or an unwritable folder is an error, never a truncated file:
// the image is encoded in memory and written through common/atomic_output.h (temporary file, rename).
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace softbench::dataset {

// How a file reaches the disk.
enum class FileWrite {
  kAtomic,     // through a temporary sibling and a rename: `path` is whole or as it was
  kInStaging,  // straight to `path`, inside a staging folder that is itself renamed into place (a
               // temporary sibling left by a killed process would end up in the resumed dataset)
};

// Writes `image` to `path` in the format its extension names (.png, .jpg), with OpenCV's imwrite
// `params`. Throws InputError naming the file when it cannot be encoded or written (every write and
// the close are checked; a partial kInStaging file is removed). Returns the SHA-256 (hex) of the
// bytes written, so that a manifest needs no second read.
std::string WriteImageFile(const std::filesystem::path& path, const cv::Mat& image, const std::vector<int>& params = {},
                    FileWrite mode = FileWrite::kAtomic);

}  // namespace softbench::dataset
