#pragma once
// A dataset's report page (`softbench report`, docs/report.md): the dataset and whatever results lie
// in it (track, eval's per-frame CSV and JSON, check's JSON, a model) read and checked first
// (ReadReportInputs), then drawn into one self-contained HTML page (MakeReportPage): gnuplot plots of
// sensors, truth, errors and trajectories, the overlay at the deepest squeeze, the result tables.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "common/csv.h"
#include "dataset/dataset.h"
#include "learning/contour_model.h"

namespace softbench::report {

// The report's input files; "" = not given.
struct ReportFiles {
  std::filesystem::path dataset;
  std::string track;       // track.csv
  std::string eval_json;   // eval --json
  std::string per_frame;   // eval --per-frame
  std::string check_json;  // check --json
  std::string model;       // a model file: its contour predicted at the deepest squeeze
};

// The file a result option names: the option's value, else the conventional name in the dataset when
// such a file exists, else none ("").
std::string ResultFile(const std::string& given, const std::filesystem::path& root, const char* conventional);

// Every file the report reads (the dataset's contents and each result given): what its output may
// never replace.
std::vector<std::filesystem::path> ReportInputPaths(const ReportFiles& files);

// Every result row of a JSON file: numbers, strings and booleans as "a.b[2]" = value; null reads
// "n/a (not measured)". Throws InputError naming the file when it is not valid JSON.
std::vector<std::pair<std::string, std::string>> ReadResultTable(const std::string& path);

// The frame of the deepest squeeze: the largest total contact force (simulated), else the largest
// sum of finger encoder counts (a recording: the fingers closed furthest).
int DeepestFrame(const std::vector<dataset::SensorSample>& sensors, const std::vector<dataset::StateSample>& state);

// Everything the page shows, read and checked.
struct ReportInputs {
  ReportFiles files;
  dataset::DatasetInfo info;
  std::vector<dataset::SensorSample> sensors;
  std::vector<dataset::StateSample> state;                    // empty on a recording
  std::vector<std::vector<dataset::Point2>> contours;         // empty on a recording
  std::vector<std::vector<dataset::LabeledPoint>> markers;    // empty on a recording
  std::optional<dataset::Track> track;
  std::optional<CsvTable> per_frame;
  std::vector<std::pair<std::string, std::string>> eval_rows, check_rows;
  std::optional<learning::ContourModel> model;
  int deepest = 0;           // DeepestFrame
  cv::Mat deepest_frame;     // its image, 8-bit BGR
};

// Reads the dataset and every result given. Throws InputError naming the file when one is missing or
// malformed, or a track is of another length: before anything is drawn.
ReportInputs ReadReportInputs(const ReportFiles& files);

struct ReportPage {
  std::string html;
  size_t plots = 0;  // plots drawn (the overlay aside)
};

// Draws the plots (one gnuplot run, in a private temporary folder) and the overlay, and lays out
// the page with every image inlined. Throws InputError when gnuplot cannot run or fails.
ReportPage MakeReportPage(const ReportInputs& inputs);

}  // namespace softbench::report
