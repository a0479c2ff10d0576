#pragma once
// A frame with what is known about it drawn on top: the exact contour, the rim markers (visible and
// hidden), the tracked nodes and a predicted contour, each in its own colour, with a legend.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "learning/contour_metrics.h"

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

// Fig. 12 of the paper as a picture: frame `frame` of the dataset at `root`, the contour a model
// predicts from its sensors (magenta) and, when the dataset has truth, the exact contour (green) with
// the prediction's error against it (in the label, and in `error`). Throws InputError for a missing frame.
struct PredictionPicture {
  cv::Mat image;
  std::optional<learning::ContourError> error;  // none without an exact contour
};
PredictionPicture DrawPrediction(const std::filesystem::path& root, const dataset::DatasetInfo& info, int frame,
                                 const std::vector<dataset::Point2>& predicted);

}  // namespace softbench::report
