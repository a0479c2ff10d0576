#pragma once
// Tracking a whole recording: the contour tracker (vision/contour_tracker.h) run over every frame of a
// frame source, the loop shared by `softbench track`, `softbench compare` and `softbench regress`.
#include <functional>
#include <optional>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "vision/contour_tracker.h"
#include "vision/frame_source.h"
#include "vision/hsv_color.h"

namespace softbench::vision {

struct RecordingTrack {
  dataset::Track track;       // every frame of the recording, node ids fixed (none kept with a sink)
  int contour_node_count = 0; // nodes 0..contour_node_count-1 lie on the contour, the rest are grid nodes
  HsvColor color;             // O_c the tracker used
  TrackerTimes times;         // per-stage wall time and frame counts
};

// Receives each frame as soon as it is tracked: frame index, nodes, and the node count (fixed from
// frame 0 on). A long recording is then streamed out instead of held in memory.
using TrackFrameSink = std::function<void(int frame, const dataset::TrackFrame& nodes, int node_count)>;

// Reads every remaining frame of `source` and tracks it with a ContourTracker of `params`. With
// `hsv_rect` (the classical-HSV variant) the object colour is the mean colour of that rectangle of the
// first frame instead of the colour GNG's. `progress`: a progress bar on a terminal (stderr). With a
// `sink`, frames go to it and `track.frames` stays empty.
// Throws InputError when the source has no frame, and whatever ContourTracker::Start/Next throw.
RecordingTrack TrackRecording(FrameSource& source, const ContourTrackerParams& params,
                              const std::optional<cv::Rect>& hsv_rect = std::nullopt, bool progress = true,
                              const TrackFrameSink& sink = {});

}  // namespace softbench::vision
