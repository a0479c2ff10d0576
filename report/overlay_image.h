#pragma once
// A frame with what is known about it drawn on top: the exact contour, the rim markers (visible and
// hidden), the tracked nodes and a predicted contour, each in its own colour, with a legend.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"

namespace softbench::report {

struct OverlayLayers {
  std::vector<dataset::Point2> exact_contour;      // green polygon (empty: not drawn)
  std::vector<dataset::LabeledPoint> markers;      // cyan = visible, red = hidden
  std::vector<dataset::Point2> tracked_nodes;      // yellow dots
  std::vector<dataset::Point2> predicted_contour;  // magenta polygon (a model's prediction)
  std::string label;                               // top-left text, e.g. "frame 123"
};

// How many times a frame `width` px wide is drawn larger: to about 640 px, 1 to 4 times (small frames
// are hard to read).
int OverlayScale(int width);

// The frame (BGR) scaled up `scale` times (small frames are hard to read) with the layers drawn.
cv::Mat DrawOverlay(const cv::Mat& frame, const OverlayLayers& layers, int scale);

}  // namespace softbench::report
