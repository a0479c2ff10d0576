#include "vision/contour_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "vision/node_projection.h"

namespace softbench::vision {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// First-frame NG: at most this many runs, stopped once no node moves more than kSettledPx in a run.
constexpr int kFirstFrameRuns = 400;
constexpr float kSettledPx = 0.01f;
// Later frames: another NG run while a node moved more than kRefitPx in the last, at most
// kMaxRunsPerFrame runs (1: one run per frame keeps NG below the segmentation's cost; more did not
// help on the simulated round ball).
constexpr float kRefitPx = 0.5f;
constexpr int kMaxRunsPerFrame = 1;
// Typical width of a printed grid line, px (turns grid pixel counts into line lengths).
constexpr double kGridLineWidthPx = 3.0;
// Grid NG inputs per node and epoch (an even stride of the grid pixels).
constexpr int kGridSamplesPerNode = 12;
// Search window: the last object box grown by max(kWindowMarginPx, kWindowMarginFraction * its size).
constexpr int kWindowMarginPx = 12;
constexpr double kWindowMarginFraction = 0.25;

std::string SizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// Contour samples of the Chan-Vese contour: every part densified to 1 px, one part after the other.
PointMatrix DenseContourSamples(const std::vector<Polygon>& contours) {
  Polygon dense;
  for (const Polygon& part : contours) {
    const Polygon d = Densify(part, 1.0);
    dense.insert(dense.end(), d.begin(), d.end());
  }
  PointMatrix samples(static_cast<int>(dense.size()), 2);
  for (int i = 0; i < static_cast<int>(dense.size()); ++i) {
    samples(i, 0) = static_cast<float>(dense[i].x);
    samples(i, 1) = static_cast<float>(dense[i].y);
  }
  return samples;
}

// The contour GNG's parameters with the node budget set by the length to cover (one node per
// node_spacing_px, at least min_nodes, at most the GNG's max_nodes).
GrowingNeuralGasParams BudgetFor(const ContourTrackerParams& params, double length_px) {
  GrowingNeuralGasParams g = params.contour_gng;
  if (params.node_spacing_px > 0) {
    const int budget = static_cast<int>(std::lround(length_px / params.node_spacing_px));
    g.max_nodes = std::clamp(budget, std::min(params.min_nodes, g.max_nodes), g.max_nodes);
  }
  return g;
}

// The contour GNG's nodes numbered in order along the outline: by nearest part (largest first,
// when the object is seen in several parts), then by arc length along it.
PointMatrix NodesAlongOutline(const PointMatrix& nodes, const std::vector<Polygon>& outline) {
  std::vector<std::tuple<int, double, int>> order;
  for (int j = 0; j < nodes.rows(); ++j) {
    int part = 0;
    PolygonProjection best;
    best.distance = 1e300;
    for (int p = 0; p < static_cast<int>(outline.size()); ++p) {
      const PolygonProjection q = ProjectOntoPolygon({nodes(j, 0), nodes(j, 1)}, outline[p]);
      if (q.distance < best.distance) best = q, part = p;
    }
    order.emplace_back(part, best.arc, j);
  }
  std::sort(order.begin(), order.end());
  PointMatrix sorted(static_cast<int>(order.size()), 2);
  for (int i = 0; i < static_cast<int>(order.size()); ++i) sorted.row(i) = nodes.row(std::get<2>(order[i]));
  return sorted;
}

// The grid GNG's nodes numbered by (y, x).
PointMatrix NodesByRow(const PointMatrix& nodes) {
  PointMatrix sorted(nodes.rows(), 2);
  std::vector<std::tuple<float, float, int>> g;
  for (int j = 0; j < nodes.rows(); ++j) g.emplace_back(nodes(j, 1), nodes(j, 0), j);
  std::sort(g.begin(), g.end());
  for (int i = 0; i < static_cast<int>(g.size()); ++i) sorted.row(i) = nodes.row(std::get<2>(g[i]));
  return sorted;
}

// Contour nodes (x, y) with their arc-length position as two extra coordinates: node k of K at
// arc position k / K, on a circle of radius arc_scale px.
PointMatrix WithArcPositions(const PointMatrix& nodes, double arc_scale) {
  const int k = static_cast<int>(nodes.rows());
  PointMatrix nodes4(k, 4);
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * i / k;
    nodes4.row(i) << nodes(i, 0), nodes(i, 1), static_cast<float>(arc_scale * std::cos(a)),
        static_cast<float>(arc_scale * std::sin(a));
  }
  return nodes4;
}

// The grid NG, from the grid GNG's nodes numbered by (y, x). Grid lines hold many more pixels per
// node than the contour: an even stride of them suffices (kGridSamplesPerNode, unless set).
std::unique_ptr<NeuralGas> MakeGridNg(const PointMatrix& grid_gng_nodes, NeuralGasParams params) {
  if (params.max_samples == 0) params.max_samples = kGridSamplesPerNode * static_cast<int>(grid_gng_nodes.rows());
  return std::make_unique<NeuralGas>(NodesByRow(grid_gng_nodes), params);
}

// NG runs on the same samples until no node moves more than kSettledPx in a run (at most
// kFirstFrameRuns runs).
void SettleOnSamples(NeuralGas* ng, const PointMatrix& samples) {
  for (int run = 0; run < kFirstFrameRuns; ++run) {
    const PointMatrix before = ng->nodes();
    ng->Fit(samples, static_cast<uint64_t>(run));
    if ((ng->nodes() - before).rowwise().norm().maxCoeff() < kSettledPx) break;
  }
}

// The colour of interest O_c: learnt by the colour GNG, or given (classical HSV: a model holding
// only the colour).
ObjectColorModel FirstFrameColor(const cv::Mat& bgr, const HsvColor* color, const ColorSegmentationParams& params) {
  if (!color) return LearnObjectColor(bgr, params);
  ObjectColorModel model;
  model.color = *color;
  return model;
}

// The first frame's GNGs: on the contour samples, and (NG with at least 8 grid points) on the grid.
struct FirstFrameGng {
  GrowingNeuralGasResult contour, grid;
  bool use_grid = false;
};

FirstFrameGng TrainFirstFrameGng(const PointMatrix& contour_samples, const PointMatrix& grid_points,
                                 double outline_length, const ContourTrackerParams& params) {
  FirstFrameGng r;
  r.contour = TrainGrowingNeuralGas(contour_samples, BudgetFor(params, outline_length));
  r.use_grid = params.method == TrackMethod::kNeuralGas && grid_points.rows() >= 8;
  if (r.use_grid) {
    // Grid lines are ~kGridLineWidthPx wide: their length is about their pixel count / that width.
    r.grid = TrainGrowingNeuralGas(grid_points, BudgetFor(params, grid_points.rows() / kGridLineWidthPx));
  }
  return r;
}

}  // namespace

GrowingNeuralGasParams ContourTrackerParams::DefaultContourGng() {
  GrowingNeuralGasParams p;
  p.max_nodes = 200;
  p.lambda = 50;
  p.epsilon_b = 0.1;
  p.epsilon_n = 0.005;
  p.max_edge_age = 40;
  p.alpha = 0.5;
  p.beta = 0.002;
  p.target_error = 0;  // node budget by default: the perimeter decides how dense the nodes are
  p.settle_steps = 3000;
  p.seed = 1;
  return p;
}

void ContourTrackerParams::Validate() const {
  std::ostringstream p;
  if (motion_threshold < 0 || motion_threshold > 255)
    p << "\n  motion_threshold = " << motion_threshold << ", expected in [0, 255]";
  if (!(arc_weight >= 0)) p << "\n  arc_weight = " << arc_weight << ", expected >= 0";
  if (!(node_spacing_px >= 0)) p << "\n  node_spacing_px = " << node_spacing_px << ", expected >= 0";
  if (min_nodes < 3) p << "\n  min_nodes = " << min_nodes << ", expected >= 3";
  if (motion_min_pixels < 1) p << "\n  motion_min_pixels = " << motion_min_pixels << ", expected >= 1";
  if (!(order.anchor_px > 0)) p << "\n  order.anchor_px = " << order.anchor_px << ", expected > 0";
  if (!(order.min_block_fraction >= 0 && order.min_block_fraction <= 1))
    p << "\n  order.min_block_fraction = " << order.min_block_fraction << ", expected in [0, 1]";
  if (order.min_block < 1) p << "\n  order.min_block = " << order.min_block << ", expected >= 1";
  if (order.max_parts < 1) p << "\n  order.max_parts = " << order.max_parts << ", expected >= 1";
  if (!(realign_px >= 0)) p << "\n  realign_px = " << realign_px << ", expected >= 0";
  if (!(min_area_ratio > 0 && min_area_ratio <= 1))
    p << "\n  min_area_ratio = " << min_area_ratio << ", expected in (0, 1]";
  std::string problems = p.str();
  auto collect = [&](auto&& validate) {
    try {
      validate();
    } catch (const InputError& e) {
      problems += std::string("\n  ") + e.what();
    }
  };
  collect([&] { segmentation.Validate(); });
  collect([&] { contour_gng.Validate(); });
  collect([&] { ng.Validate(); });
  collect([&] { chan_vese.Validate(); });
  if (!problems.empty()) throw InputError("contour tracker parameters:" + problems);
}

ContourTracker::ContourTracker(const ContourTrackerParams& params) : params_(params) {
  params_.Validate();
  // With node order kept by construction the inputs take interpolated arc positions on every frame
  // (uniform ones along a single part pulled rim nodes along the rim: oval_ball per-marker error
  // 13.9 against 12.0 px); without it, uniform ones on single-part frames restore order after merges.
  uniform_arc_on_one_part_ = !params_.keep_order;
  if (params_.method == TrackMethod::kChanVese) params_.segmentation.detect_grid = false;
}

dataset::TrackFrame ContourTracker::Start(const cv::Mat& bgr, const HsvColor* color) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw InputError("first frame: expected a non-empty 8-bit colour image, got " + SizeText(bgr.size()) +
                     " of type " + std::to_string(bgr.type()));
  }
  const auto t0 = Clock::now();
  size_ = bgr.size();
  frame_ = 0;
  times_ = TrackerTimes{};
  times_.frames = 1;

  // Colour of interest O_c: learnt by the colour GNG, or given (classical HSV).
  color_model_ = FirstFrameColor(bgr, color, params_.segmentation);
  color_ = color_model_.color;
  const auto t1 = Clock::now();
  times_.color_gng_s = Seconds(t0, t1);

  // Segment the first frame at O_c.
  segmenter_ = std::make_unique<ColorSegmenter>(color_, params_.segmentation);
  segmenter_->Segment(bgr, &seg_);
  if (!seg_.found) {
    throw InputError("first frame: no object of colour " + ToString(color_) + " found (" +
                     std::to_string(seg_.area_px) + " px within tolerance after filtering, expected >= " +
                     std::to_string(params_.segmentation.min_area_px) + ")");
  }
  first_area_px_ = seg_.area_px;
  UpdateWindow();

  // The contour samples: Sobel edges (NG) or the level-set contour (Chan-Vese), plus grid points.
  PointMatrix contour_samples = seg_.contour_points;
  if (params_.method == TrackMethod::kChanVese) {
    chan_vese_ = std::make_unique<ChanVeseSegmenter>(params_.chan_vese);
    chan_vese_->Segment(seg_.filtered);
    contours_ = chan_vese_->Contours(params_.segmentation.min_area_px, kMinPartFraction);
    contour_samples = DenseContourSamples(contours_);
  }
  if (contour_samples.rows() < 8) {
    throw InputError("first frame: the object's contour has " + std::to_string(contour_samples.rows()) +
                     " points, expected at least 8");
  }

  // Contour GNG: the compact contour M_GNG (Table I, step 1); a second GNG on the grid points. Two
  // networks rather than one on the union (the paper's P_c u P_g) so that a contour node never
  // wanders onto a grid line where it meets the rim: node roles stay fixed.
  // The object's outline: every part's boundary (a finger across the object splits it).
  const std::vector<Polygon> outline = ExternalContours(seg_.mask);
  double outline_length = 0;
  for (const Polygon& part : outline) outline_length += Perimeter(part);
  const auto t2 = Clock::now();
  const FirstFrameGng gng = TrainFirstFrameGng(contour_samples, seg_.grid_points, outline_length, params_);
  const auto t3 = Clock::now();
  times_.contour_gng_s = Seconds(t2, t3);

  // Node identity: contour nodes numbered in order along the contour, then grid nodes by (y, x).
  const PointMatrix contour_nodes = NodesAlongOutline(gng.contour.nodes, outline);
  contour_nodes_ = static_cast<int>(contour_nodes.rows());
  // Ordered NG: contour nodes and inputs carry their arc-length position along the contour as two
  // extra coordinates, so a node cannot jump across a narrow notch (a finger) to the far side.
  ordered_ = params_.method == TrackMethod::kNeuralGas && params_.arc_weight > 0 &&
             params_.segmentation.contour_points == ContourPoints::kBoundary;
  if (ordered_) {
    // The inputs take their arc positions from the nodes (ArcCoordinates).
    arc_scale_ = params_.arc_weight * outline_length / (2 * M_PI);
    ng_ = std::make_unique<NeuralGas>(WithArcPositions(contour_nodes, arc_scale_), params_.ng);
  } else {
    ng_ = std::make_unique<NeuralGas>(contour_nodes, params_.ng);
  }
  if (gng.use_grid) grid_ng_ = MakeGridNg(gng.grid.nodes, params_.ng);
  if (params_.method == TrackMethod::kNeuralGas) SettleFirstFrame(contour_samples);
  CollectNodes();
  if (params_.method == TrackMethod::kNeuralGas) SetContourFromNodes();

  // Reference grey frame for motion detection.
  cv::cvtColor(bgr, reference_gray_, cv::COLOR_BGR2GRAY);
  lost_ = false;
  times_.fitted = 1;
  times_.first_frame_s = Seconds(t0, Clock::now());
  return Emit(dataset::TrackStatus::kFitted);
}

// NG on the first frame too, run until the nodes settle, so that frame 0 sits at the NG fixed point
// the later frames keep (GNG and NG place nodes slightly differently); then the node order, and the
// first frame's outline and rows for the drift correction.
void ContourTracker::SettleFirstFrame(const PointMatrix& contour_samples) {
  if (ordered_) {
    // The inputs' arc positions follow the nodes: recomputed before every run.
    for (int run = 0; run < kFirstFrameRuns; ++run) {
      const PointMatrix before = ng_->nodes();
      ArcCoordinates(contour_samples, seg_.part_starts, &ordered_samples_);
      ng_->Fit(ordered_samples_, static_cast<uint64_t>(run));
      if ((ng_->nodes() - before).leftCols(2).rowwise().norm().maxCoeff() < kSettledPx) break;
    }
  } else {
    SettleOnSamples(ng_.get(), contour_samples);
  }
  if (grid_ng_) SettleOnSamples(grid_ng_.get(), seg_.grid_points);
  KeepOrder();
  first_outline_ = OutlineMatcher();
  if (params_.realign_px > 0 && params_.segmentation.contour_points == ContourPoints::kBoundary &&
      seg_.part_starts.size() == 2) {
    first_outline_ = OutlineMatcher(seg_.contour_points, 0, seg_.part_starts[1], seg_.area_px, size_);
    first_rows_ = ng_->nodes();
    first_arc_scale_ = arc_scale_;
    if (grid_ng_) first_grid_rows_ = grid_ng_->nodes();
  }
}

dataset::TrackFrame ContourTracker::Next(const cv::Mat& bgr) {
  if (!ng_) throw InputError("contour tracker: Next() called before Start()");
  ++frame_;
  if (bgr.type() != CV_8UC3 || bgr.size() != size_) {
    throw InputError("frame " + std::to_string(frame_) + ": " + SizeText(bgr.size()) + " of type " +
                     std::to_string(bgr.type()) + ", expected " + SizeText(size_) +
                     " 8-bit colour like the first frame");
  }
  ++times_.frames;

  // Motion: grey-level difference to the last fitted frame (so slow motion accumulates until seen).
  const auto t0 = Clock::now();
  cv::cvtColor(bgr, gray_, cv::COLOR_BGR2GRAY);
  cv::Mat diff;
  cv::absdiff(gray_, reference_gray_, diff);
  cv::threshold(diff, diff, params_.motion_threshold, 255, cv::THRESH_BINARY);
  const bool motion = cv::countNonZero(diff) >= params_.motion_min_pixels;
  times_.motion_s += Seconds(t0, Clock::now());
  if (!motion && !lost_) {
    ++times_.held;
    return Emit(dataset::TrackStatus::kHeld);
  }
  if (!Fit(bgr, frame_)) {
    lost_ = true;
    ++times_.lost;
    return Emit(dataset::TrackStatus::kLost);
  }
  lost_ = false;
  std::swap(reference_gray_, gray_);
  ++times_.fitted;
  return Emit(dataset::TrackStatus::kFitted);
}

bool ContourTracker::Fit(const cv::Mat& bgr, long frame) {
  // Segment at O_c: threshold, median, merge, Sobel; in a search window around the last object,
  // again on the whole frame when the object is not found there or reaches the window's edge.
  if (window_.area() > 0) {
    segmenter_->Segment(bgr, &seg_, &times_.segmentation, &window_);
    if (!seg_.found || seg_.touches_window) segmenter_->Segment(bgr, &seg_, &times_.segmentation);
  } else {
    segmenter_->Segment(bgr, &seg_, &times_.segmentation);
  }
  UpdateWindow();
  if (!seg_.found || seg_.area_px < params_.min_area_ratio * first_area_px_) return false;
  // Optionally (not the default) an object seen in separate parts is lost.
  if (params_.lose_split_object && seg_.regions > 1) return false;

  const auto t0 = Clock::now();
  bool ok = true;
  if (params_.method == TrackMethod::kNeuralGas) {
    // NG started from the previous nodes (Table I, step 2); grid nodes keep their place when the
    // grid is not seen in this frame.
    if (seg_.contour_points.rows() < contour_nodes_) {
      ok = false;
    } else if (RealignToFirstFrame()) {
      CollectNodes();
      SetContourFromNodes();
    } else {
      // Thin parts (node_order.h: e.g. a strip of side face) are left out of the NG's inputs: their
      // length-proportional pull would draw rim nodes off the rim; the order step gives them the few
      // nodes their outline needs.
      RestoreThinNodes();
      const std::vector<int>& starts = seg_.part_starts;
      std::vector<int> kept_parts;
      for (size_t q = 0; q + 1 < starts.size(); ++q)
        if (!params_.keep_order || !IsThinPart(seg_.contour_points, starts, static_cast<int>(q), params_.order))
          kept_parts.push_back(static_cast<int>(q));
      if (kept_parts.size() + 1 == starts.size()) {
        RefitUntilSettled(seg_.contour_points, starts, frame);  // ordered NG: arc coordinates added inside
      } else {
        std::vector<int> ng_starts{0};
        for (int q : kept_parts) ng_starts.push_back(ng_starts.back() + starts[q + 1] - starts[q]);
        PointMatrix ng_points(ng_starts.back(), 2);
        for (size_t k = 0; k < kept_parts.size(); ++k) {
          const int q = kept_parts[k];
          ng_points.middleRows(ng_starts[k], starts[q + 1] - starts[q]) =
              seg_.contour_points.middleRows(starts[q], starts[q + 1] - starts[q]);
        }
        RefitUntilSettled(ng_points, ng_starts, frame);
      }
      KeepOrder();
      if (grid_ng_ && seg_.grid_points.rows() >= grid_ng_->nodes().rows()) {
        grid_ng_->Fit(seg_.grid_points, static_cast<uint64_t>(frame));
      }
      CollectNodes();
      SetContourFromNodes();
    }
  } else {
    // Chan-Vese from the previous level set, on the pre-segmented image; nodes move to their nearest
    // point on the new contour.
    chan_vese_->Segment(seg_.filtered);
    std::vector<Polygon> c = chan_vese_->Contours(params_.segmentation.min_area_px, kMinPartFraction);
    if (c.empty() || c[0].size() < 8) {
      ok = false;
    } else {
      contours_ = std::move(c);
      for (int i = 0; i < contour_nodes_; ++i) {
        PolygonProjection best;
        best.distance = 1e300;
        for (const Polygon& part : contours_) {
          const PolygonProjection q = ProjectOntoPolygon({nodes_(i, 0), nodes_(i, 1)}, part);
          if (q.distance < best.distance) best = q;
        }
        nodes_(i, 0) = static_cast<float>(best.point.x);
        nodes_(i, 1) = static_cast<float>(best.point.y);
      }
    }
  }
  times_.fit_s += Seconds(t0, Clock::now());
  return ok;
}

void ContourTracker::UpdateWindow() {
  // The object's box grown by a margin that covers fast motion; empty (whole frame) when not found.
  if (!params_.search_window || !seg_.found) {
    window_ = cv::Rect();
    return;
  }
  const cv::Rect& b = seg_.box;
  const int m = std::max(kWindowMarginPx, static_cast<int>(kWindowMarginFraction * std::max(b.width, b.height)));
  window_ = cv::Rect(b.x - m, b.y - m, b.width + 2 * m, b.height + 2 * m) & cv::Rect(0, 0, size_.width, size_.height);
}

void ContourTracker::RefitUntilSettled(const PointMatrix& samples, const std::vector<int>& part_starts, long frame) {
  // kMaxRunsPerFrame NG runs per frame normally; up to kFirstFrameRuns, until settled, when resuming
  // after lost frames (the contour may have changed a lot meanwhile).
  const int max_runs = lost_ ? kFirstFrameRuns : kMaxRunsPerFrame;
  for (int run = 0; run < max_runs; ++run) {
    const PointMatrix before = ng_->nodes();
    if (ordered_) {
      ArcCoordinates(samples, part_starts, &ordered_samples_);
      ng_->Fit(ordered_samples_, static_cast<uint64_t>(frame) * 1000 + run);
    } else {
      ng_->Fit(samples, static_cast<uint64_t>(frame) * 1000 + run);
    }
    const float moved = (ng_->nodes() - before).leftCols(2).rowwise().norm().maxCoeff();
    if (moved < (lost_ ? kSettledPx : kRefitPx)) break;
  }
}

void ContourTracker::KeepOrder() {
  // Needs ordered boundary chains (ContourPoints::kBoundary); the Sobel edge pixels are unordered.
  if (!params_.keep_order || params_.segmentation.contour_points != ContourPoints::kBoundary) return;
  PointMatrix w = ng_->nodes();
  const NodeOrderResult r = EnforceNodeOrder(seg_.contour_points, seg_.part_starts, &w, order_direction_, params_.order);
  order_direction_ = r.direction;
  // Nodes put on a thin part keep their fitted rows for the next frame's NG (RestoreThinNodes).
  thin_nodes_ = r.thin_nodes;
  thin_rows_.resize(static_cast<int>(thin_nodes_.size()), ng_->nodes().cols());
  for (size_t k = 0; k < thin_nodes_.size(); ++k) thin_rows_.row(static_cast<int>(k)) = ng_->nodes().row(thin_nodes_[k]);
  if (r.moved > 0) ng_->set_nodes(std::move(w));
}

bool ContourTracker::RealignToFirstFrame() {
  if (first_outline_.empty() || seg_.part_starts.size() != 2 ||
      !first_outline_.Matches(seg_.contour_points, 0, seg_.part_starts[1], seg_.area_px, params_.realign_px)) {
    return false;
  }
  ng_->set_nodes(first_rows_);
  arc_scale_ = first_arc_scale_;  // the radius the rows' arc coordinates were fitted at
  if (grid_ng_) grid_ng_->set_nodes(first_grid_rows_);
  thin_nodes_.clear();
  ++times_.realigned;
  return true;
}

void ContourTracker::RestoreThinNodes() {
  if (thin_nodes_.empty()) return;
  PointMatrix w = ng_->nodes();
  for (size_t k = 0; k < thin_nodes_.size(); ++k) w.row(thin_nodes_[k]) = thin_rows_.row(static_cast<int>(k));
  ng_->set_nodes(std::move(w));
}

void ContourTracker::ArcCoordinates(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* out) {
  // The arc-position circle's radius follows the contour's length: arc_weight * length / 2pi, so that
  // arc and image distances compare. The nodes' arc coordinates are re-scaled to it.
  const int n = static_cast<int>(points.rows());
  double length = 0;
  for (size_t p = 0; p + 1 < part_starts.size(); ++p) {
    length += ClosedChainLength(points, part_starts[p], part_starts[p + 1]);
  }
  const double scale = params_.arc_weight * length / (2 * M_PI);
  PointMatrix w = ng_->nodes();
  if (arc_scale_ > 0 && scale > 0) w.rightCols(2) *= static_cast<float>(scale / arc_scale_);
  arc_scale_ = scale;
  ng_->set_nodes(w);

  const int K = contour_nodes_;
  out->resize(n, 4);
  const float r = static_cast<float>(arc_scale_);
  if (part_starts.size() == 2 && n > 0 && uniform_arc_on_one_part_) {
    // One part: inputs at uniform arc positions along the traced chain, anchored at node 0's nearest
    // input (so positions continue from frame to frame). This pulls nodes back into order along the
    // whole contour, e.g. after the parts of a split object have merged again.
    int j0 = 0;
    float best = 1e30f;
    for (int j = 0; j < n; ++j) {
      const float dx = points(j, 0) - w(0, 0), dy = points(j, 1) - w(0, 1);
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, j0 = j;
    }
    const double s0 = std::atan2(w(0, 3), w(0, 2)) / (2 * M_PI);
    for (int j = 0; j < n; ++j) {
      const double a = 2 * M_PI * (static_cast<double>(j - j0) / n + s0);
      out->row(j) << points(j, 0), points(j, 1), static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a));
    }
    return;
  }
  // Several parts: each input takes the arc position of the nodes it lies between: its nearest node k
  // and whichever of k's neighbours along the contour (k - 1 or k + 1) gives the nearer segment,
  // interpolated along that segment. Arc positions thus continue from frame to frame and part to part.
  for (int j = 0; j < n; ++j) {
    const float x = points(j, 0), y = points(j, 1);
    int k = 0;
    float best = 1e30f;
    for (int i = 0; i < K; ++i) {
      const float dx = w(i, 0) - x, dy = w(i, 1) - y;
      const float d = dx * dx + dy * dy;
      if (d < best) best = d, k = i;
    }
    float best_seg = 1e30f, t_best = 0;
    int other = k;
    for (int nb : {(k + K - 1) % K, (k + 1) % K}) {
      const float ax = w(nb, 0) - w(k, 0), ay = w(nb, 1) - w(k, 1);
      const float len2 = ax * ax + ay * ay;
      const float t = len2 > 0 ? std::clamp(((x - w(k, 0)) * ax + (y - w(k, 1)) * ay) / len2, 0.f, 1.f) : 0.f;
      const float qx = w(k, 0) + t * ax - x, qy = w(k, 1) + t * ay - y;
      const float d = qx * qx + qy * qy;
      if (d < best_seg) best_seg = d, t_best = t, other = nb;
    }
    float cx = (1 - t_best) * w(k, 2) + t_best * w(other, 2);
    float cy = (1 - t_best) * w(k, 3) + t_best * w(other, 3);
    const float norm = std::hypot(cx, cy);
    if (norm > 1e-6f) cx *= r / norm, cy *= r / norm;
    out->row(j) << x, y, cx, cy;
  }
}

void ContourTracker::CollectNodes() {
  const int g = grid_ng_ ? static_cast<int>(grid_ng_->nodes().rows()) : 0;
  nodes_.resize(contour_nodes_ + g, 2);
  nodes_.topRows(contour_nodes_) = ng_->nodes().leftCols(2);
  if (params_.project_nodes && params_.segmentation.contour_points == ContourPoints::kBoundary) ProjectNodesOntoContour();
  if (g) nodes_.bottomRows(g) = grid_ng_->nodes();
}

void ContourTracker::ProjectNodesOntoContour() {
  PointMatrix contour = nodes_.topRows(contour_nodes_);
  ProjectNodesOntoChains(seg_.contour_points, seg_.part_starts, &contour);
  nodes_.topRows(contour_nodes_) = contour;
}

void ContourTracker::SetContourFromNodes() {
  // One polygon through the contour nodes in id order per part of the segmented object: each node
  // belongs to the part of its nearest contour point.
  const std::vector<int>& starts = seg_.part_starts;
  const int parts = std::max(1, static_cast<int>(starts.size()) - 1);
  contours_.assign(parts, Polygon());
  const PointMatrix& pts = seg_.contour_points;
  for (int i = 0; i < contour_nodes_; ++i) {
    int part = 0;
    if (parts > 1) {
      float best_d = 1e30f;
      for (int p = 0; p < parts; ++p)
        for (int j = starts[p]; j < starts[p + 1]; ++j) {
          const float dx = pts(j, 0) - nodes_(i, 0), dy = pts(j, 1) - nodes_(i, 1);
          if (dx * dx + dy * dy < best_d) best_d = dx * dx + dy * dy, part = p;
        }
    }
    contours_[part].emplace_back(nodes_(i, 0), nodes_(i, 1));
  }
  contours_.erase(std::remove_if(contours_.begin(), contours_.end(), [](const Polygon& p) { return p.empty(); }),
                  contours_.end());
}

dataset::TrackFrame ContourTracker::Emit(dataset::TrackStatus status) const {
  dataset::TrackFrame f;
  f.status = status;
  if (status == dataset::TrackStatus::kLost) return f;
  f.nodes.resize(nodes_.rows());
  for (int i = 0; i < nodes_.rows(); ++i) f.nodes[i] = {nodes_(i, 0), nodes_(i, 1)};
  return f;
}

}  // namespace softbench::vision
