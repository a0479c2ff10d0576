#include "learning/prediction_io.h"

#include <cmath>

#include "common/csv.h"
#include "common/error.h"
#include "learning/samples.h"

namespace softbench::learning {
namespace {

// The frame column of a row: a whole number an int holds (1e30 would not convert).
int FrameNumber(double v, const std::string& source, size_t row) {
  if (v >= 0 && v <= 1e9 && v == std::floor(v)) return static_cast<int>(v);
  throw InputError(source + " line " + std::to_string(row + 2) + ": frame = " + FormatCsvNumber(v) +
                   ", expected an integer in 0..1000000000");
}

}  // namespace

SensorReadings ReadSensorReadingsCsv(const std::string& path) {
  const CsvTable table = ReadCsv(path, {"p1", "p2", "p3", "f1", "f2", "f3"});
  int frame_column = -1;
  for (size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c] == "frame") frame_column = static_cast<int>(c);
  }
  if (table.rows.empty()) throw InputError(path + ": no data rows");
  SensorReadings readings;
  readings.inputs.resize(kInputCount, static_cast<Eigen::Index>(table.rows.size()));
  for (size_t r = 0; r < table.rows.size(); ++r) {
    for (int v = 0; v < kInputCount; ++v) readings.inputs(v, r) = table.rows[r][table.Column(kInputNames[v], path)];
    readings.frames.push_back(frame_column >= 0 ? FrameNumber(table.rows[r][frame_column], path, r)
                                                : static_cast<int>(r));
  }
  return readings;
}

std::vector<std::string> OutsideTrainingRange(const ContourModel& model, const Eigen::MatrixXd& inputs) {
  std::vector<std::string> warnings;
  const Normalization& z = model.input_normalization;
  for (int v = 0; v < z.size(); ++v) {
    const double lo = inputs.row(v).minCoeff(), hi = inputs.row(v).maxCoeff();
    const double n_lo = (lo - z.lower[v]) / z.span[v], n_hi = (hi - z.lower[v]) / z.span[v];
    if (n_lo < -0.1 || n_hi > 1.1) {
      warnings.push_back(z.names[v] + " in [" + FormatCsvNumber(lo) + ", " + FormatCsvNumber(hi) +
                         "] reaches beyond the training range [" + FormatCsvNumber(z.lower[v]) + ", " +
                         FormatCsvNumber(z.lower[v] + z.span[v]) + "]");
    }
  }
  return warnings;
}

std::string PredictionCsv(const Eigen::MatrixXd& contours, int node_count, const std::vector<int>* frames) {
  std::string text = frames ? "frame,node,x,y\n" : "node,x,y\n";
  for (Eigen::Index c = 0; c < contours.cols(); ++c) {
    for (int k = 0; k < node_count; ++k) {
      if (frames) text += std::to_string((*frames)[c]) + ",";
      text += std::to_string(k) + "," + FormatCsvNumber(contours(2 * k, c)) + "," +
              FormatCsvNumber(contours(2 * k + 1, c)) + "\n";
    }
  }
  return text;
}

}  // namespace softbench::learning
