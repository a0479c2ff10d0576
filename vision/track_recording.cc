#include "vision/track_recording.h"

#include "common/error.h"
#include "common/progress_bar.h"
#include "vision/hsv_threshold.h"

namespace softbench::vision {

RecordingTrack TrackRecording(FrameSource& source, const ContourTrackerParams& params,
                              const std::optional<cv::Rect>& hsv_rect, bool progress,
                              const TrackFrameSink& sink) {
  // Step 1 on the first frame, with the user's colour when a rectangle is given.
  cv::Mat frame;
  if (!source.Read(&frame)) throw InputError(source.input().string() + ": no frames");
  ContourTracker tracker(params);
  std::optional<HsvColor> given;
  if (hsv_rect) given = MeanColorInRectangle(frame, *hsv_rect);
  RecordingTrack out;
  dataset::TrackFrame first;
  try {
    first = tracker.Start(frame, given ? &*given : nullptr);
  } catch (const InputError& e) {
    // The tracker sees pixels only ("first frame: no object colour found…"): name the input.
    throw InputError(source.input().string() + ": " + e.what());
  }
  out.track.node_count = tracker.node_count();
  int frames_done = 0;
  auto emit = [&](dataset::TrackFrame&& tracked) {
    if (sink) {
      sink(frames_done, tracked, out.track.node_count);
    } else {
      out.track.frames.push_back(std::move(tracked));
    }
    ++frames_done;
  };
  emit(std::move(first));

  // Step 2 on every later frame.
  std::optional<ProgressBar> bar;
  if (progress) bar.emplace(source.frame_count() > 0 ? source.frame_count() : 0, "track");
  while (source.Read(&frame)) {
    emit(tracker.Next(frame));
    if (bar) bar->Update(frames_done);
  }
  if (bar) bar->Finish();
  out.contour_node_count = tracker.contour_node_count();
  out.color = tracker.color();
  out.times = tracker.times();
  return out;
}

}  // namespace softbench::vision
