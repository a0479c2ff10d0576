#include "vision/dataset_evaluation.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/progress_bar.h"
#include "dataset/image_file.h"
#include "vision/frame_source.h"
#include "vision/hsv_threshold.h"
#include "vision/metrics.h"
#include "vision/overlay.h"

namespace softbench::vision {
namespace {
namespace fs = std::filesystem;
using dataset::TrackStatus;

// A tracked node lies on the contour when it is this close to the exact contour on frame 0; grid nodes
// lie at least the grid margin (3 px) inside.
constexpr double kContourNodePx = 2.5;
// A contour node is paired with a rim marker only when a marker visible on frame 0 lies this close
// (the node sits on the rim there, not on the edge of a finger over the object).
constexpr double kMarkerPairPx = 2.0;

MarkerScore ScoreOf(const MarkerErrorMeter& m, int pairs, bool displacement) {
  MarkerScore s;
  s.pairs = pairs;
  s.mean_px = m.Mean();
  if (displacement) s.displacement_mean_px = m.DisplacementMean();
  // Drift compares the first and last frames; on a short dataset 100-frame windows would overlap (on 30
  // frames both were the same frames), so each window is at most half of them.
  const int frames = static_cast<int>(m.per_frame().size());
  s.window_frames = std::max(1, std::min(100, frames / 2));
  s.first_window_px = m.MeanOfFirst(s.window_frames);
  s.last_window_px = m.MeanOfLast(s.window_frames);
  return s;
}

// Ground truth: contours (required), markers and grid (optional: empty when absent).
struct GroundTruth {
  std::vector<std::vector<dataset::Point2>> contours;
  std::vector<std::vector<dataset::LabeledPoint>> markers, grid;
};

GroundTruth ReadGroundTruth(const dataset::DatasetPaths& paths, const dataset::DatasetInfo& info) {
  GroundTruth t;
  t.contours = dataset::ReadContours(paths.Contours(), info.frame_count);
  if (fs::exists(paths.Markers())) t.markers = dataset::ReadLabeledPoints(paths.Markers(), info.frame_count);
  if (info.has_grid && fs::exists(paths.Grid())) t.grid = dataset::ReadLabeledPoints(paths.Grid(), info.frame_count);
  return t;
}

// Frame i's exact mask; throws InputError when it cannot be read or has not the dataset's size.
cv::Mat ReadExactMask(const dataset::DatasetPaths& paths, const dataset::DatasetInfo& info, int i) {
  const cv::Mat m = cv::imread(paths.Mask(i).string(), cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw InputError(paths.Mask(i).string() + ": cannot read the exact mask");
  if (m.cols != info.width || m.rows != info.height) {
    throw InputError(paths.Mask(i).string() + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                     ", expected " + std::to_string(info.width) + "x" + std::to_string(info.height));
  }
  return m;
}

// The classical HSV method's rectangle: the one given, else one inside the exact mask of frame 0.
cv::Rect ClassicalRectangle(const EvaluationOptions& options, const dataset::DatasetPaths& paths) {
  if (options.hsv_rect) return *options.hsv_rect;
  const cv::Mat mask = cv::imread(paths.Mask(0).string(), cv::IMREAD_GRAYSCALE);
  if (mask.empty()) {
    throw InputError("the classical HSV method needs --hsv-rect x,y,w,h (a rectangle inside the object on the "
                     "first frame)");
  }
  return RectangleInsideMask(mask);
}

// Node roles: known_k > 0 (the tracker's own count, or options.contour_nodes for a given track):
// nodes 0..K-1 on the contour in order, the rest interior (grid nodes); else nodes within
// kContourNodePx of the exact contour on frame 0, in arc-length order. Throws InputError when the
// track is lost on frame 0, when frame 0 has no exact contour, or when known_k exceeds the track's
// nodes.
NodeRoles ChooseNodeRoles(const dataset::TrackFrame& f0, const GroundTruth& truth, const dataset::DatasetPaths& paths,
                          int known_k, int node_count) {
  if (f0.status == TrackStatus::kLost) throw InputError("the track is lost on frame 0; nothing to evaluate");
  const Polygon exact0 = geometry::ToPolygon(truth.contours[0]);
  if (exact0.empty()) throw InputError(paths.Contours().string() + ": frame 0 has no exact contour");
  NodeRoles roles;
  if (known_k > node_count) {
    throw InputError("--contour-nodes = " + std::to_string(known_k) + ", expected at most the track's " +
                     std::to_string(node_count) + " nodes");
  }
  if (known_k > 0) {
    for (int i = 0; i < node_count; ++i) (i < known_k ? roles.contour : roles.interior).push_back(i);
  } else {
    roles = ClassifyNodes(f0.nodes, exact0, kContourNodePx);
  }
  return roles;
}

// Per-marker and per-grid-point meters, each when measurable from frame 0.
struct PointMeters {
  std::optional<MarkerErrorMeter> marker, grid;
};

// The meters paired on frame 0; a warning for each measure that cannot be taken.
PointMeters PairPointMeters(const GroundTruth& truth, const dataset::TrackFrame& f0, const NodeRoles& roles,
                            std::vector<std::string>* warnings) {
  PointMeters m;
  if (roles.contour.empty()) {
    // Said, so that a track far off the object is not mistaken for an unscored method.
    char why[256];
    std::snprintf(why, sizeof why,
                  "no node of the track lies within %.1f px of the exact contour on frame 0: Hausdorff and "
                  "per-marker error not measured (--contour-nodes K names the contour nodes)",
                  kContourNodePx);
    warnings->push_back(why);
  }
  const auto& markers = truth.markers;
  if (!markers.empty() && !roles.contour.empty() && !markers[0].empty()) {
    m.marker.emplace(f0.nodes, roles.contour, markers[0], kMarkerPairPx);
  } else if (!markers.empty() && markers[0].empty()) {
    warnings->push_back("no marker on frame 0: per-marker error not measured");
  }
  const auto& grid = truth.grid;
  if (!grid.empty() && !roles.interior.empty() && !grid[0].empty()) m.grid.emplace(f0.nodes, roles.interior, grid[0]);
  return m;
}

// The proposed segmentation's boundary: one polygon per part (the NG's inputs).
std::vector<Polygon> SegmentationParts(const FrameSegmentation& seg) {
  std::vector<Polygon> seg_parts;
  for (size_t p = 0; p + 1 < seg.part_starts.size(); ++p) {
    Polygon q;
    for (int j = seg.part_starts[p]; j < seg.part_starts[p + 1]; ++j)
      q.emplace_back(seg.contour_points(j, 0), seg.contour_points(j, 1));
    if (!q.empty()) seg_parts.push_back(std::move(q));
  }
  return seg_parts;
}

// One frame of the NG track (or the given track): Hausdorff (eqs. 2-3), node order and per-marker
// error into fs and score; a lost frame (or one without exact boundary) counts as lost and gives the
// meters an empty frame.
void ScoreTrackFrame(const dataset::TrackFrame& tf, const NodeRoles& roles, const std::vector<Polygon>& exact_parts,
                     double diameter, const GroundTruth& truth, int i, PointMeters* meters, TrackingScore* score,
                     FrameScore* fs) {
  if (tf.status == TrackStatus::kLost || exact_parts.empty()) {
    score->lost += tf.status == TrackStatus::kLost;
    if (meters->marker) meters->marker->Add({}, {});
    if (meters->grid) meters->grid->Add({}, {});
    return;
  }
  // The tracked contour: the contour nodes grouped by their nearest exact part, each group a
  // polygon in id order; node order is checked along each part.
  Polygon contour;
  for (int id : roles.contour) contour.emplace_back(tf.nodes[id].x, tf.nodes[id].y);
  if (contour.size() >= 3) {
    fs->hausdorff_ng = Hausdorff(GroupByNearestPart(contour, exact_parts), exact_parts);
    score->AddHausdorff(fs->hausdorff_ng, diameter);
  }
  const int swaps = CountOrderSwaps(contour, exact_parts);
  fs->swaps = swaps;
  score->swaps += swaps;
  score->swap_frames += swaps > 0;
  if (meters->marker) fs->marker_mean = meters->marker->Add(tf.nodes, truth.markers[i]);
  if (meters->grid) meters->grid->Add(tf.nodes, truth.grid[i]);
}

// One frame of Chan-Vese: lost frames are not scored against a stale contour.
void ScoreChanVeseFrame(const ContourTracker& chan_vese, TrackStatus status, const std::vector<Polygon>& exact_parts,
                        double diameter, TrackingScore* score, FrameScore* fs) {
  if (status == TrackStatus::kLost || chan_vese.contour().empty() || exact_parts.empty()) {
    score->lost += status == TrackStatus::kLost || chan_vese.contour().empty();
  } else {
    fs->hausdorff_chan_vese = Hausdorff(chan_vese.contours(), exact_parts);
    score->AddHausdorff(fs->hausdorff_chan_vese, diameter);
  }
}

// The methods compared, started on frame 0: the proposed tracker (GNG colour O_c, NG; its O_c is
// used for a given track too), the proposed and classical HSV segmenters, Chan-Vese when asked.
struct Methods {
  std::unique_ptr<ContourTracker> ng;
  dataset::TrackFrame ng_frame;  // the tracker's last frame
  std::optional<ColorSegmenter> proposed, classical;
  std::unique_ptr<ContourTracker> chan_vese;
};

// Starts every method on frame 0; sets r's colours and rectangle.
Methods StartMethods(const cv::Mat& frame, const EvaluationOptions& options, const dataset::DatasetPaths& paths,
                     DatasetEvaluation* r) {
  const ContourTrackerParams& params = options.params;
  Methods m;
  m.ng = std::make_unique<ContourTracker>(params);
  m.ng_frame = m.ng->Start(frame);
  r->color = m.ng->color();
  r->hsv_rect = ClassicalRectangle(options, paths);
  m.proposed.emplace(r->color, params.segmentation);
  m.classical.emplace(MakeHsvThresholdSegmenter(frame, r->hsv_rect, params.segmentation));
  r->classical_color = m.classical->color();
  ContourTrackerParams cv_params = params;
  cv_params.method = TrackMethod::kChanVese;
  if (options.chan_vese) {
    m.chan_vese = std::make_unique<ContourTracker>(cv_params);
    m.chan_vese->Start(frame, &r->color);
  }
  return m;
}

// What is summed over the frames besides r's own scores.
struct RunningScores {
  PixelErrorMeter e_proposed, e_classical;
  TrackingScore chan_vese;
  PointMeters points;
};

// Segmentation error E (eq. 1), proposed and classical, and the Hausdorff distance of the proposed
// segmentation's boundary, on one frame.
void ScoreSegmentations(const Methods& m, const cv::Mat& frame, const cv::Mat& exact_mask,
                        const std::vector<Polygon>& exact_parts, FrameSegmentation* seg, RunningScores* s,
                        FrameScore* fs) {
  m.proposed->Segment(frame, seg);
  s->e_proposed.Add(CountPixelErrors(seg->mask, exact_mask));
  const std::vector<Polygon> seg_parts = SegmentationParts(*seg);
  fs->tracked_parts = static_cast<int>(seg_parts.size());
  if (!seg_parts.empty() && !exact_parts.empty()) fs->hausdorff_segmentation = Hausdorff(seg_parts, exact_parts);
  m.classical->Segment(frame, seg);
  s->e_classical.Add(CountPixelErrors(seg->mask, exact_mask));
}

// Frame i with its nodes drawn (the first contour_prefix as contour nodes), into the overlay folder.
void WriteOverlayFrame(const cv::Mat& frame, const dataset::TrackFrame& tf, int contour_prefix,
                       const fs::path& overlay_dir, int i) {
  cv::Mat pic = frame.clone();
  DrawTrackedNodes(tf, contour_prefix, &pic);
  dataset::WriteImageFile(overlay_dir / dataset::FrameFileName(i), pic);
}

// The scores summed over the frames into r.
void FinishScores(const Methods& m, const RunningScores& s, DatasetEvaluation* r) {
  r->e_proposed = s.e_proposed.E();
  r->e_classical = s.e_classical.E();
  r->ng_times = m.ng->times();
  if (m.chan_vese) {
    r->chan_vese = s.chan_vese;
    r->chan_vese_times = m.chan_vese->times();
  }
  if (s.points.marker) r->markers = ScoreOf(*s.points.marker, s.points.marker->pairs(), true);
  if (s.points.grid) r->grid = ScoreOf(*s.points.grid, s.points.grid->pairs(), false);
}

}  // namespace

void TrackingScore::AddHausdorff(double h, double diameter) {
  hausdorff_sum += h;
  hausdorff_max = std::max(hausdorff_max, h);
  if (diameter > 0) hausdorff_norm_sum += h / diameter;
  ++measured;
}

DatasetEvaluation EvaluateDataset(const fs::path& root, const EvaluationOptions& options) {
  FrameSource source(root);
  if (source.kind() != InputKind::kDataset) {
    throw InputError(root.string() + ": not a dataset folder (no dataset.json); eval needs exact ground truth");
  }
  DatasetEvaluation r;
  r.info = *source.info();
  const dataset::DatasetInfo& info = r.info;
  const dataset::DatasetPaths paths{root};
  dataset::RequireTruth(info, root, "eval");
  const int frames = options.frames > 0 ? std::min(options.frames, info.frame_count) : info.frame_count;
  const ContourTrackerParams& params = options.params;
  params.Validate();
  r.frames = frames;
  r.tolerance = params.segmentation.tolerance;
  const GroundTruth truth = ReadGroundTruth(paths, info);
  std::optional<dataset::Track> given_track;
  if (!options.track.empty()) given_track = dataset::ReadTrackOfDataset(options.track, info, paths.Info());
  r.given_track = given_track.has_value();

  // Frame 0: every method started.
  cv::Mat frame;
  if (!source.Read(&frame)) throw InputError(root.string() + ": no frames");
  const cv::Mat first_frame = frame.clone();
  Methods m = StartMethods(frame, options, paths, &r);
  dataset::Track& track = r.track;
  track.node_count = given_track ? given_track->node_count : m.ng->node_count();
  const auto track_frame = [&](int i) -> const dataset::TrackFrame& {
    return given_track ? given_track->frames[i] : m.ng_frame;
  };

  // Node roles: the tracker's own (contour nodes 0..K-1 in order, then grid nodes); for a given track,
  // options.contour_nodes K, else nodes within kContourNodePx of the exact contour on frame 0.
  const dataset::TrackFrame& f0 = track_frame(0);
  const int known_k = given_track ? options.contour_nodes : m.ng->contour_node_count();
  const NodeRoles roles = ChooseNodeRoles(f0, truth, paths, known_k, track.node_count);
  r.nodes = track.node_count;
  r.contour_nodes = static_cast<int>(roles.contour.size());
  r.overlay_contour_prefix = known_k > 0 ? known_k : 0;
  RunningScores s;
  s.points = PairPointMeters(truth, f0, roles, &r.warnings);

  FrameSegmentation seg;
  TrackStatus cv_status = TrackStatus::kFitted;
  std::optional<ProgressBar> bar;
  if (options.progress) bar.emplace(frames, "eval");
  for (int i = 0; i < frames; ++i) {
    if (i > 0) {
      if (!source.Read(&frame)) throw InputError(root.string() + ": frame " + std::to_string(i) + " is missing");
      if (!given_track) m.ng_frame = m.ng->Next(frame);
      if (m.chan_vese) cv_status = m.chan_vese->Next(frame).status;
    }
    const cv::Mat exact_mask = ReadExactMask(paths, info, i);
    const double diameter = Diameter(geometry::ToPolygon(truth.contours[i]));
    // The exact visible boundary: every part of the exact mask the trackers would count as a part
    // (a finger across the object splits it; docs/vision.md, "Occluded and split objects").
    const std::vector<Polygon> exact_parts =
        ExternalContours(exact_mask, params.segmentation.min_area_px, kMinPartFraction);
    FrameScore fs;
    fs.frame = i;
    fs.exact_parts = static_cast<int>(exact_parts.size());
    ScoreSegmentations(m, frame, exact_mask, exact_parts, &seg, &s, &fs);
    const dataset::TrackFrame& tf = track_frame(i);
    track.frames.push_back(tf);
    ScoreTrackFrame(tf, roles, exact_parts, diameter, truth, i, &s.points, &r.ng, &fs);
    if (m.chan_vese) ScoreChanVeseFrame(*m.chan_vese, cv_status, exact_parts, diameter, &s.chan_vese, &fs);
    r.per_frame.push_back(fs);
    if (!options.overlay_dir.empty()) WriteOverlayFrame(frame, tf, r.overlay_contour_prefix, options.overlay_dir, i);
    if (bar) bar->Update(i + 1);
  }
  if (bar) bar->Finish();
  if (!options.overlay_dir.empty()) {
    dataset::WriteImageFile(options.overlay_dir / "trajectories.png", DrawTrajectories(first_frame, track));
  }
  FinishScores(m, s, &r);
  return r;
}

}  // namespace softbench::vision
