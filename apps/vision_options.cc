#include "apps/vision_options.h"

#include "apps/flag_checks.h"

namespace softbench::apps {
namespace {

CLI::Validator InRange(vision::SettingRange r) { return FiniteIn(r.min, r.max); }

}  // namespace

void AddVisionFlags(CLI::App* cmd, vision::TrackerSettings* f) {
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
      ->check(InRange(vision::kNodeSpacingRange));
  cmd->add_option("--max-nodes", f->max_nodes, "Node budget of the contour GNG (default 200)")
      ->check(InRange(vision::kMaxNodesRange));
  cmd->add_option("--motion-threshold", f->motion_threshold,
                  "Grey levels a pixel must change by to count as motion (default 8)")
      ->check(InRange(vision::kMotionThresholdRange));
  cmd->add_option("--median", f->median, "Median filter aperture, odd (default 5)")
      ->check(InRange(vision::kMedianRange));
  cmd->add_option("--restore", f->restore,
                  "After the median, thresholded pixels within this many px of its output come back (the "
                  "corners it rounds off; default 1; 0 = off)")
      ->check(InRange(vision::kRestoreRange));
  cmd->add_option("--arc-weight", f->arc_weight,
                  "Ordered NG: weight of the arc-length coordinates (default 0.25; 0 = plain 2-D NG)")
      ->check(InRange(vision::kArcWeightRange));
  cmd->add_option("--ng-epochs", f->ng_epochs, "Batch neural-gas epochs per tracked frame (default 5)")
      ->check(InRange(vision::kNgEpochsRange));
  cmd->add_option("--shade-min-value", f->shade_min_value,
                  "Shaded faces: pixels of O_c's hue and saturation (within 0.1) count as object down to this V "
                  "(default 0.1; 0 = off: the tolerance box only)")
      ->check(InRange(vision::kShadeMinValueRange));
  cmd->add_option("--close", f->close,
                  "Gridded objects: aperture of the morphological closing that bridges the grid lines before the "
                  "median (default 7; 0 = off)")
      ->check(InRange(vision::kCloseRange));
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
      ->check(InRange(vision::kRealignRange));
  cmd->add_option("--seed", f->seed, "Seed of the GNG and NG input sequences")->capture_default_str();
}

}  // namespace softbench::apps
