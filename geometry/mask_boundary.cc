#include "geometry/mask_boundary.h"

#include <algorithm>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace softbench::geometry {

namespace {
Polygon ToPolygon(const PixelChain& chain) {
  Polygon out;
  out.reserve(chain.size());
  for (const cv::Point& p : chain) out.emplace_back(p.x, p.y);
  return out;
}
}  // namespace

double RegionSize(const PixelChain& chain) { return cv::contourArea(chain) + chain.size(); }

std::vector<int> LargestFirst(const std::vector<PixelChain>& chains) {
  std::vector<double> size(chains.size());
  for (size_t i = 0; i < chains.size(); ++i) size[i] = RegionSize(chains[i]);
  std::vector<int> order(chains.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] > size[b]; });
  return order;
}

std::vector<PixelChain> ExternalContourChains(const cv::Mat& mask) {
  std::vector<PixelChain> chains;
  cv::findContours(mask, chains, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<PixelChain> out;
  out.reserve(chains.size());
  for (int i : LargestFirst(chains)) out.push_back(std::move(chains[i]));
  return out;
}

PixelChain LargestContourChain(const cv::Mat& mask) {
  std::vector<PixelChain> chains = ExternalContourChains(mask);
  return chains.empty() ? PixelChain{} : std::move(chains.front());
}

Polygon LargestContour(const cv::Mat& mask) { return ToPolygon(LargestContourChain(mask)); }

std::vector<Polygon> ExternalContours(const cv::Mat& mask, double min_size_px, double min_fraction) {
  const std::vector<PixelChain> chains = ExternalContourChains(mask);
  std::vector<Polygon> out;
  for (size_t k = 0; k < chains.size(); ++k) {
    const double size = RegionSize(chains[k]);
    if (k > 0 && (size < min_size_px || size < min_fraction * RegionSize(chains[0]))) continue;
    out.push_back(ToPolygon(chains[k]));
  }
  return out;
}

}  // namespace softbench::geometry
