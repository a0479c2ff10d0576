#pragma once
// A point in pixel coordinates: x right, y down, origin at the top-left pixel's centre (the dataset
// format's convention, docs/dataset.md). Plain data, no OpenCV: learning/ uses it without OpenCV.

namespace softbench::geometry {

struct Point2 {
  double x = 0;  // px, right
  double y = 0;  // px, down
};

}  // namespace softbench::geometry
