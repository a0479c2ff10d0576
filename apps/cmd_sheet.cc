// softbench sheet: a contact sheet of a dataset's frames with the exact contour and markers drawn.
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "dataset/dataset.h"
#include "dataset/image_file.h"

namespace softbench::apps {

namespace {

struct SheetArgs {
  std::string dataset;
  std::string out;
  int tiles = 8;
  int columns = 4;
};

void Run(const SheetArgs& a) {
  if (a.tiles < 1) throw InputError("--tiles = " + std::to_string(a.tiles) + ", expected >= 1");
  // The sheet is one image in memory: 400 tiles of 640x480 are ~370 MB.
  if (a.tiles > 400) throw InputError("--tiles = " + std::to_string(a.tiles) + ", expected at most 400");
  if (a.columns < 1) throw InputError("--columns = " + std::to_string(a.columns) + ", expected >= 1");
  const dataset::DatasetPaths paths{a.dataset};
  if (!a.out.empty()) CheckOutputSparesInputs(a.out, paths.Contents(), "--out");
  const dataset::DatasetInfo info = dataset::ReadInfo(paths.Info());
  dataset::RequireTruth(info, paths.root, "sheet");
  const auto contours = dataset::ReadContours(paths.Contours(), info.frame_count);
  const auto markers = dataset::ReadLabeledPoints(paths.Markers(), info.frame_count);
  const auto grid = dataset::ReadLabeledPoints(paths.Grid(), info.frame_count);
  const int tiles = std::max(1, std::min(a.tiles, info.frame_count));
  const int columns = std::max(1, std::min(a.columns, tiles));
  const int rows = (tiles + columns - 1) / columns;
  cv::Mat sheet(rows * info.height, columns * info.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int t = 0; t < tiles; ++t) {
    const int frame = tiles == 1 ? 0 : static_cast<int>(std::lround(double(t) * (info.frame_count - 1) / (tiles - 1)));
    cv::Mat image = cv::imread(paths.Frame(frame).string(), cv::IMREAD_COLOR);
    if (image.empty()) throw InputError(paths.Frame(frame).string() + ": missing or unreadable frame");
    if (image.cols != info.width || image.rows != info.height) {
      throw InputError(paths.Frame(frame).string() + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                       ", expected " + std::to_string(info.width) + "x" + std::to_string(info.height) + " as dataset.json states");
    }
    std::vector<cv::Point> polygon;
    for (const auto& p : contours[frame]) polygon.push_back({int(std::lround(p.x)), int(std::lround(p.y))});
    if (!polygon.empty()) cv::polylines(image, polygon, true, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
    for (const auto& m : markers[frame]) {
      cv::circle(image, {int(std::lround(m.p.x)), int(std::lround(m.p.y))}, 1,
                 m.visible ? cv::Scalar(255, 255, 0) : cv::Scalar(0, 0, 255), cv::FILLED);
    }
    for (const auto& g : grid[frame]) {
      if (g.visible) cv::circle(image, {int(std::lround(g.p.x)), int(std::lround(g.p.y))}, 1, cv::Scalar(255, 0, 255), cv::FILLED);
    }
    cv::putText(image, "frame " + std::to_string(frame), {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    image.copyTo(sheet(cv::Rect((t % columns) * info.width, (t / columns) * info.height, info.width, info.height)));
  }
  const std::string out = a.out.empty() ? (paths.root / "contact_sheet.png").string() : a.out;
  dataset::WriteImageFile(out, sheet);
  std::printf("wrote %s (%d frames: green = exact contour, cyan = visible markers, red = hidden markers)\n",
              out.c_str(), tiles);
}

}  // namespace

void AddSheetCommand(CLI::App& app) {
  auto a = std::make_shared<SheetArgs>();
  CLI::App* cmd = app.add_subcommand("sheet", "Contact sheet PNG of a dataset with its exact contours drawn");
  cmd->add_option("DATASET", a->dataset, "Dataset folder")->required();
  cmd->add_option("--out", a->out, "PNG to write (default: DATASET/contact_sheet.png)");
  cmd->add_option("--tiles", a->tiles, "Number of frames, evenly spaced")->capture_default_str();
  cmd->add_option("--columns", a->columns, "Tiles per row")->capture_default_str();
  cmd->callback([a] { Run(*a); });
}

}  // namespace softbench::apps
