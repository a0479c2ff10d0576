#pragma once
// Frame and mask images as the dataset format stores them (docs/dataset.md): fixed PNG settings, so
// the same pixels always give the same bytes (generate's determinism, import's frames), written
// whole or not at all, and hashed as they are written (the manifest's SHA-256 without a second read).
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace softbench::dataset {

enum class PngKind {
  kFrame,  // 8-bit BGR camera frame (stored as RGB PNG)
  kMask,   // 0/255 mask, stored as a 1-bit PNG (8x faster to encode, half the size)
};

// Encodes `image`, writes it to `path` and returns the SHA-256 (hex) of the bytes written. Throws
// InputError naming the file when it cannot be encoded or written.
std::string WriteDatasetPng(const std::filesystem::path& path, const cv::Mat& image, PngKind kind);

}  // namespace softbench::dataset
