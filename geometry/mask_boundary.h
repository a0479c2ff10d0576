#pragma once
// Outer boundaries of the regions of a binary mask, and the one rule for which region is the
// largest. The exact truth (sim's truth/contours.csv, dataset's truth checks) and the measurements
// (vision's segmentation, Chan-Vese, evaluation) all pick "the largest" with RegionSize, so truth and
// measurement score the same part of an object seen in pieces.
#include <vector>

#include <opencv2/core.hpp>

#include "geometry/polygon.h"

namespace softbench::geometry {

using PixelChain = std::vector<cv::Point>;  // a boundary as OpenCV traces it (cv::findContours)

// The size of a region from its outer boundary chain: the area the chain encloses (cv::contourArea)
// plus the number of its points. The one measure of "largest": unlike the area alone it counts a
// region one pixel thick (area 0) by its length, so a long sliver outranks a small blob. With every
// boundary pixel kept (CHAIN_APPROX_NONE) it is close to the region's pixel count.
double RegionSize(const PixelChain& chain);

// Indices into `chains`, largest first by RegionSize; equal sizes keep their order in `chains`
// (OpenCV's tracing order), so the largest is the first of the largest.
std::vector<int> LargestFirst(const std::vector<PixelChain>& chains);

// Outer boundaries (RETR_EXTERNAL: holes are not boundaries) of the regions of a binary mask (8U,
// non-zero = inside), every boundary pixel kept (CHAIN_APPROX_NONE), largest first (LargestFirst).
// Empty when the mask is empty.
std::vector<PixelChain> ExternalContourChains(const cv::Mat& mask);

// The largest region's outer boundary chain (the first of ExternalContourChains); empty when the mask
// is empty.
PixelChain LargestContourChain(const cv::Mat& mask);

// The same as a polygon through the boundary pixel centres.
Polygon LargestContour(const cv::Mat& mask);

// The outer boundaries as polygons through their boundary pixel centres, largest first. Regions whose
// RegionSize is below `min_size_px` or below `min_fraction` of the largest region's are left out; the
// largest is always kept. Empty when the mask is empty.
std::vector<Polygon> ExternalContours(const cv::Mat& mask, double min_size_px = 0, double min_fraction = 0);

}  // namespace softbench::geometry
