#pragma once
// What `predict` reads and writes besides the model: a CSV of sensor readings (a sensors.csv works),
// the warnings for readings outside the training range, and the predicted contours as CSV.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learning/contour_model.h"

namespace softbench::learning {

// Readings as network inputs, one column per row of the file, and each row's frame.
struct SensorReadings {
  Eigen::MatrixXd inputs;   // kInputCount x rows
  std::vector<int> frames;  // the "frame" column, or 0, 1, 2, ... without one
};

// A CSV with columns p1,p2,p3,f1,f2,f3 and an optional frame column (an integer in 0..1e9). Throws
// InputError naming the file (and the line) for a missing column, no data rows or a bad frame.
SensorReadings ReadSensorReadingsCsv(const std::string& path);

// One warning per input whose readings reach more than 10 % of its training span beyond the range the
// model was trained on: extrapolation is allowed, but the network never saw such inputs.
std::vector<std::string> OutsideTrainingRange(const ContourModel& model, const Eigen::MatrixXd& inputs);

// The predicted contours (2K x N) as CSV: "node,x,y" for one contour (frames == nullptr), else
// "frame,node,x,y" (the layout of track.csv) with the frame of each column.
std::string PredictionCsv(const Eigen::MatrixXd& contours, int node_count, const std::vector<int>* frames);

}  // namespace softbench::learning
