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

  // Ground truth: contours (required), markers and grid (optional).
  const auto contours = dataset::ReadContours(paths.Contours(), info.frame_count);
  std::vector<std::vector<dataset::LabeledPoint>> markers, grid;
  if (fs::exists(paths.Markers())) markers = dataset::ReadLabeledPoints(paths.Markers(), info.frame_count);
  if (info.has_grid && fs::exists(paths.Grid())) grid = dataset::ReadLabeledPoints(paths.Grid(), info.frame_count);
  std::optional<dataset::Track> given_track;
  if (!options.track.empty()) given_track = dataset::ReadTrackOfDataset(options.track, info, paths.Info());
  r.given_track = given_track.has_value();

  auto read_mask = [&](int i) {
    const cv::Mat m = cv::imread(paths.Mask(i).string(), cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw InputError(paths.Mask(i).string() + ": cannot read the exact mask");
    if (m.cols != info.width || m.rows != info.height) {
      throw InputError(paths.Mask(i).string() + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                       ", expected " + std::to_string(info.width) + "x" + std::to_string(info.height));
    }
    return m;
  };

  // Frame 0: proposed (GNG colour, NG), classical HSV (rectangle colour), Chan-Vese (same O_c).
  cv::Mat frame;
  if (!source.Read(&frame)) throw InputError(root.string() + ": no frames");
  const cv::Mat first_frame = frame.clone();
  ContourTracker ng(params);
  dataset::TrackFrame ng_frame = ng.Start(frame);
  r.color = ng.color();
  cv::Rect rect;
  if (options.hsv_rect) {
    rect = *options.hsv_rect;
  } else {
    const cv::Mat mask = cv::imread(paths.Mask(0).string(), cv::IMREAD_GRAYSCALE);
    if (mask.empty()) {
      throw InputError("the classical HSV method needs --hsv-rect x,y,w,h (a rectangle inside the object on the "
                       "first frame)");
    }
    rect = RectangleInsideMask(mask);
  }
  r.hsv_rect = rect;
  const ColorSegmenter proposed(r.color, params.segmentation);
  const ColorSegmenter classical = MakeHsvThresholdSegmenter(frame, rect, params.segmentation);
  r.classical_color = classical.color();
  ContourTrackerParams cv_params = params;
  cv_params.method = TrackMethod::kChanVese;
  std::unique_ptr<ContourTracker> chan_vese;
  if (options.chan_vese) {
    chan_vese = std::make_unique<ContourTracker>(cv_params);
    chan_vese->Start(frame, &r.color);
  }

  dataset::Track& track = r.track;
  track.node_count = given_track ? given_track->node_count : ng.node_count();
  const auto track_frame = [&](int i) -> const dataset::TrackFrame& {
    return given_track ? given_track->frames[i] : ng_frame;
  };

  // Node roles: the tracker's own (contour nodes 0..K-1 in order, then grid nodes); for a given track,
  // options.contour_nodes K, else nodes within kContourNodePx of the exact contour on frame 0, in
  // arc-length order.
  const dataset::TrackFrame& f0 = track_frame(0);
  if (f0.status == TrackStatus::kLost) throw InputError("the track is lost on frame 0; nothing to evaluate");
  const Polygon exact0 = geometry::ToPolygon(contours[0]);
  if (exact0.empty()) throw InputError(paths.Contours().string() + ": frame 0 has no exact contour");
  NodeRoles roles;
  const int known_k = given_track ? options.contour_nodes : ng.contour_node_count();
  if (known_k > track.node_count) {
    throw InputError("--contour-nodes = " + std::to_string(known_k) + ", expected at most the track's " +
                     std::to_string(track.node_count) + " nodes");
  }
  if (known_k > 0) {
    for (int i = 0; i < track.node_count; ++i) (i < known_k ? roles.contour : roles.interior).push_back(i);
  } else {
    roles = ClassifyNodes(f0.nodes, exact0, kContourNodePx);
  }
  r.nodes = track.node_count;
  r.contour_nodes = static_cast<int>(roles.contour.size());
  r.overlay_contour_prefix = known_k > 0 ? known_k : 0;
  if (roles.contour.empty()) {
    // Said, so that a track far off the object is not mistaken for an unscored method.
    char why[256];
    std::snprintf(why, sizeof why,
                  "no node of the track lies within %.1f px of the exact contour on frame 0: Hausdorff and "
                  "per-marker error not measured (--contour-nodes K names the contour nodes)",
                  kContourNodePx);
    r.warnings.push_back(why);
  }
  std::optional<MarkerErrorMeter> marker_meter, grid_meter;
  if (!markers.empty() && !roles.contour.empty() && !markers[0].empty()) {
    marker_meter.emplace(f0.nodes, roles.contour, markers[0], kMarkerPairPx);
  } else if (!markers.empty() && markers[0].empty()) {
    r.warnings.push_back("no marker on frame 0: per-marker error not measured");
  }
  if (!grid.empty() && !roles.interior.empty() && !grid[0].empty()) grid_meter.emplace(f0.nodes, roles.interior, grid[0]);

  PixelErrorMeter e_proposed, e_classical;
  TrackingScore cv_stats;
  FrameSegmentation seg;
  TrackStatus cv_status = TrackStatus::kFitted;
  std::optional<ProgressBar> bar;
  if (options.progress) bar.emplace(frames, "eval");
  for (int i = 0; i < frames; ++i) {
    if (i > 0) {
      if (!source.Read(&frame)) throw InputError(root.string() + ": frame " + std::to_string(i) + " is missing");
      if (!given_track) ng_frame = ng.Next(frame);
      if (chan_vese) cv_status = chan_vese->Next(frame).status;
    }
    const cv::Mat truth = read_mask(i);
    const Polygon exact = geometry::ToPolygon(contours[i]);
    const double diameter = Diameter(exact);
    // The exact visible boundary: every part of the exact mask the trackers would count as a part
    // (a finger across the object splits it; docs/vision.md, "Occluded and split objects").
    const std::vector<Polygon> exact_parts = ExternalContours(truth, params.segmentation.min_area_px, kMinPartFraction);

    FrameScore fs;
    fs.frame = i;
    fs.exact_parts = static_cast<int>(exact_parts.size());
    // Segmentation error E (eq. 1), proposed and classical, on every frame.
    proposed.Segment(frame, &seg);
    e_proposed.Add(CountPixelErrors(seg.mask, truth));
    {
      std::vector<Polygon> seg_parts;
      for (size_t p = 0; p + 1 < seg.part_starts.size(); ++p) {
        Polygon q;
        for (int j = seg.part_starts[p]; j < seg.part_starts[p + 1]; ++j)
          q.emplace_back(seg.contour_points(j, 0), seg.contour_points(j, 1));
        if (!q.empty()) seg_parts.push_back(std::move(q));
      }
      fs.tracked_parts = static_cast<int>(seg_parts.size());
      if (!seg_parts.empty() && !exact_parts.empty()) fs.hausdorff_segmentation = Hausdorff(seg_parts, exact_parts);
    }
    classical.Segment(frame, &seg);
    e_classical.Add(CountPixelErrors(seg.mask, truth));

    // Tracking: Hausdorff (eqs. 2-3), node order, per-marker error.
    const dataset::TrackFrame& tf = track_frame(i);
    track.frames.push_back(tf);
    if (tf.status == TrackStatus::kLost || exact_parts.empty()) {
      r.ng.lost += tf.status == TrackStatus::kLost;
      if (marker_meter) marker_meter->Add({}, {});
      if (grid_meter) grid_meter->Add({}, {});
    } else {
      // The tracked contour: the contour nodes grouped by their nearest exact part, each group a
      // polygon in id order; node order is checked along each part.
      Polygon contour;
      for (int id : roles.contour) contour.emplace_back(tf.nodes[id].x, tf.nodes[id].y);
      if (contour.size() >= 3) {
        fs.hausdorff_ng = Hausdorff(GroupByNearestPart(contour, exact_parts), exact_parts);
        r.ng.AddHausdorff(fs.hausdorff_ng, diameter);
      }
      const int swaps = CountOrderSwaps(contour, exact_parts);
      fs.swaps = swaps;
      r.ng.swaps += swaps;
      r.ng.swap_frames += swaps > 0;
      if (marker_meter) fs.marker_mean = marker_meter->Add(tf.nodes, markers[i]);
      if (grid_meter) grid_meter->Add(tf.nodes, grid[i]);
    }
    // Chan-Vese lost frames are not scored against a stale contour.
    if (chan_vese) {
      if (cv_status == TrackStatus::kLost || chan_vese->contour().empty() || exact_parts.empty()) {
        cv_stats.lost += cv_status == TrackStatus::kLost || chan_vese->contour().empty();
      } else {
        fs.hausdorff_chan_vese = Hausdorff(chan_vese->contours(), exact_parts);
        cv_stats.AddHausdorff(fs.hausdorff_chan_vese, diameter);
      }
    }
    r.per_frame.push_back(fs);
    if (!options.overlay_dir.empty()) {
      cv::Mat pic = frame.clone();
      DrawTrackedNodes(tf, r.overlay_contour_prefix, &pic);
      dataset::WriteImageFile(options.overlay_dir / dataset::FrameFileName(i), pic);
    }
    if (bar) bar->Update(i + 1);
  }
  if (bar) bar->Finish();
  if (!options.overlay_dir.empty()) {
    dataset::WriteImageFile(options.overlay_dir / "trajectories.png", DrawTrajectories(first_frame, track));
  }

  // The scores.
  r.e_proposed = e_proposed.E();
  r.e_classical = e_classical.E();
  r.ng_times = ng.times();
  if (chan_vese) {
    r.chan_vese = cv_stats;
    r.chan_vese_times = chan_vese->times();
  }
  if (marker_meter) r.markers = ScoreOf(*marker_meter, marker_meter->pairs(), true);
  if (grid_meter) r.grid = ScoreOf(*grid_meter, grid_meter->pairs(), false);
  return r;
}

}  // namespace softbench::vision
