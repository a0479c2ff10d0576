#include "apps/vision_options.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "apps/flag_checks.h"
#include "common/error.h"
#include "vision/hsv_threshold.h"

namespace softbench::apps {

namespace fs = std::filesystem;

std::vector<double> ParseNumbers(const std::string& flag, const std::string& text, size_t count,
                                 const char* meaning) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    try {
      size_t used = 0;
      const double d = std::stod(cell, &used);
      if (used != cell.size() || !std::isfinite(d)) throw std::invalid_argument(cell);
      v.push_back(d);
    } catch (const std::exception&) {
      throw InputError(flag + " = '" + text + "': '" + cell + "' is not a finite number (expected " + meaning + ")");
    }
  }
  if (v.size() != count) {
    throw InputError(flag + " = '" + text + "': expected " + std::to_string(count) + " comma-separated values (" +
                     meaning + ")");
  }
  return v;
}

cv::Rect ParseRect(const std::string& flag, const std::string& text) {
  const auto v = ParseNumbers(flag, text, 4, "x,y,width,height in pixels");
  const cv::Rect r(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3]));
  if (r.width <= 0 || r.height <= 0) throw InputError(flag + " = '" + text + "': width and height must be > 0");
  return r;
}

void WarnAboutIgnoredFlags(const VisionFlags& f, const vision::ContourTrackerParams& params) {
  if (f.close && !params.segmentation.detect_grid) {
    std::fprintf(stderr, "warning: --close %d is ignored: grid points are not tracked (the closing runs only with "
                 "them; --grid on tracks them)\n", *f.close);
  }
}

vision::ContourTrackerParams MakeParams(const VisionFlags& f, const std::optional<dataset::DatasetInfo>& info) {
  vision::ContourTrackerParams p;
  if (!f.roi.empty()) p.segmentation.roi = ParseRect("--roi", f.roi);
  if (!f.tolerance.empty()) {
    const auto t = ParseNumbers("--tolerance", f.tolerance, 3, "h,s,v half-widths in [0,1]");
    p.segmentation.tolerance = {t[0], t[1], t[2]};
  }
  bool grid = false;
  if (f.grid == "on") {
    grid = true;
  } else if (f.grid == "auto") {
    grid = info && info->has_grid;
  }
  if (grid) {
    p.segmentation.detect_grid = true;
    p.segmentation.close_ksize = f.close.value_or(7);
  }
  if (f.node_spacing) p.node_spacing_px = *f.node_spacing;
  if (f.max_nodes) p.contour_gng.max_nodes = *f.max_nodes;
  if (f.motion_threshold) p.motion_threshold = *f.motion_threshold;
  if (f.median) p.segmentation.median_ksize = *f.median;
  if (f.restore) p.segmentation.restore_px = *f.restore;
  if (f.arc_weight) p.arc_weight = *f.arc_weight;
  if (f.ng_epochs) p.ng.epochs = *f.ng_epochs;
  p.keep_order = f.node_order != "off";
  p.project_nodes = f.project_nodes != "off";
  if (f.realign) p.realign_px = *f.realign;
  if (f.shade_min_value) p.segmentation.shade_min_value = *f.shade_min_value;
  p.segmentation.gng.seed = f.seed;
  p.contour_gng.seed = f.seed;
  p.ng.seed = f.seed;
  p.Validate();
  return p;
}

cv::Rect HsvRectangle(const VisionFlags& f, const fs::path& dataset_root, bool is_dataset) {
  if (!f.hsv_rect.empty()) return ParseRect("--hsv-rect", f.hsv_rect);
  if (is_dataset) {
    const fs::path mask_path = dataset::DatasetPaths{dataset_root}.Mask(0);
    const cv::Mat mask = cv::imread(mask_path.string(), cv::IMREAD_GRAYSCALE);
    if (!mask.empty()) return vision::RectangleInsideMask(mask);
  }
  throw InputError("the classical HSV method needs --hsv-rect x,y,w,h (a rectangle inside the object on the "
                   "first frame)");
}

namespace {

CLI::Validator InRange(SettingRange r) { return FiniteIn(r.min, r.max); }

}  // namespace

void AddVisionFlags(CLI::App* cmd, VisionFlags* f) {
  cmd->add_option("--roi", f->roi, "Region of interest x,y,w,h (px) for the first-frame colour clustering");
  cmd->add_option("--hsv-rect", f->hsv_rect,
                  "Rectangle x,y,w,h inside the object whose mean colour the classical HSV method uses "
                  "(default on datasets: a square inside the exact mask of frame 0)");
  cmd->add_option("--tolerance", f->tolerance,
                  "HSV tolerance half-widths h,s,v in [0,1] (default 0.06,0.40,0.30; the paper used "
                  "0.09,0.09,0.02)");
  cmd->add_option("--grid", f->grid, "Track grid points too: auto (dataset.json has_grid), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd->add_option("--node-spacing", f->node_spacing, "Contour px per node of the contour GNG (default 5; 0 = "
                                                     "always --max-nodes)")
      ->check(InRange(kNodeSpacingRange));
  cmd->add_option("--max-nodes", f->max_nodes, "Node budget of the contour GNG (default 200)")
      ->check(InRange(kMaxNodesRange));
  cmd->add_option("--motion-threshold", f->motion_threshold,
                  "Grey levels a pixel must change by to count as motion (default 8)")
      ->check(InRange(kMotionThresholdRange));
  cmd->add_option("--median", f->median, "Median filter aperture, odd (default 5)")
      ->check(InRange(kMedianRange));
  cmd->add_option("--restore", f->restore,
                  "After the median, thresholded pixels within this many px of its output come back (the "
                  "corners it rounds off; default 1; 0 = off)")
      ->check(InRange(kRestoreRange));
  cmd->add_option("--arc-weight", f->arc_weight,
                  "Ordered NG: weight of the arc-length coordinates (default 0.25; 0 = plain 2-D NG)")
      ->check(InRange(kArcWeightRange));
  cmd->add_option("--ng-epochs", f->ng_epochs, "Batch neural-gas epochs per tracked frame (default 5)")
      ->check(InRange(kNgEpochsRange));
  cmd->add_option("--shade-min-value", f->shade_min_value,
                  "Shaded faces: pixels of O_c's hue and saturation (within 0.1) count as object down to this V "
                  "(default 0.1; 0 = off: the tolerance box only)")
      ->check(InRange(kShadeMinValueRange));
  cmd->add_option("--close", f->close,
                  "Gridded objects: aperture of the morphological closing that bridges the grid lines before the "
                  "median (default 7; 0 = off)")
      ->check(InRange(kCloseRange));
  cmd->add_option("--node-order", f->node_order,
                  "on: after each NG fit, an order-preserving assignment to the parts' boundaries keeps node "
                  "order by construction; off: the NG's positions as they are")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--project-nodes", f->project_nodes,
                  "on: each emitted contour node is the NG node moved onto its nearest point of the traced "
                  "boundary (the NG keeps its own nodes); off: the NG's nodes as they are")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--realign", f->realign,
                  "Drift correction: on a frame whose traced boundary lies within this many px of the first "
                  "frame's everywhere, the nodes go back to their first-frame places (default 1; 0 = off)")
      ->check(InRange(kRealignRange));
  cmd->add_option("--seed", f->seed, "Seed of the GNG and NG input sequences")->capture_default_str();
}

}  // namespace softbench::apps
