#include "vision/outline_match.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "geometry/hausdorff.h"

namespace softbench::vision {

double ClosedChainLength(const PointMatrix& points, int begin, int end) {
  double length = 0;
  for (int i = begin; i < end; ++i) {
    const int j = i + 1 < end ? i + 1 : begin;
    length += std::hypot(points(j, 0) - points(i, 0), points(j, 1) - points(i, 1));
  }
  return length;
}

OutlineMatcher::OutlineMatcher(const PointMatrix& points, int begin, int end, int area_px, cv::Size size)
    : area_px_(area_px) {
  if (end - begin < 3 || size.area() <= 0) return;
  std::vector<cv::Point> chain;
  chain.reserve(end - begin);
  for (int i = begin; i < end; ++i) {
    chain.emplace_back(static_cast<int>(std::lround(points(i, 0))), static_cast<int>(std::lround(points(i, 1))));
  }
  length_px_ = ClosedChainLength(points, begin, end);
  // The outline drawn as pixels; the distance map gives each pixel's distance to the nearest of them.
  cv::Mat outline(size, CV_8U, cv::Scalar(0));
  cv::polylines(outline, std::vector<std::vector<cv::Point>>{chain}, true, cv::Scalar(255));
  std::vector<cv::Point> outline_pixels;
  cv::findNonZero(outline, outline_pixels);
  distance_ = geometry::PixelDistanceMap(outline_pixels, size);
}

double OutlineMatcher::Distance(const PointMatrix& points, int begin, int end) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  std::vector<cv::Point> chain;
  chain.reserve(end - begin);
  for (int i = begin; i < end; ++i) {
    chain.emplace_back(static_cast<int>(std::lround(points(i, 0))), static_cast<int>(std::lround(points(i, 1))));
    if (!distance_->Contains(chain.back())) return std::numeric_limits<double>::infinity();
  }
  // Directed Hausdorff distance (eq. 3) from the chain's pixels to the outline's.
  return geometry::DirectedPointSetHausdorff(chain, *distance_);
}

bool OutlineMatcher::Matches(const PointMatrix& points, int begin, int end, int area_px, double tolerance_px) const {
  if (empty() || end - begin < 3) return false;
  if (std::abs(area_px - area_px_) > tolerance_px * length_px_) return false;
  return Distance(points, begin, end) <= tolerance_px;
}

}  // namespace softbench::vision
