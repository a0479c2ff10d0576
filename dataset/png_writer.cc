#include "dataset/png_writer.h"

#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "dataset/image_file.h"

namespace softbench::dataset {

std::string WriteDatasetPng(const std::filesystem::path& path, const cv::Mat& image, PngKind kind) {
  static const std::vector<int> kFrameParams = {cv::IMWRITE_PNG_COMPRESSION, 3};
  static const std::vector<int> kMaskParams = {cv::IMWRITE_PNG_COMPRESSION, 3, cv::IMWRITE_PNG_BILEVEL, 1};
  // Written in place: dataset files go into a staging folder that is renamed into place whole.
  return WriteImageFile(path, image, kind == PngKind::kMask ? kMaskParams : kFrameParams, FileWrite::kInStaging);
}

}  // namespace softbench::dataset
