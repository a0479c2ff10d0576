#pragma once
// What `eval` and `track` report: the JSON report (the paper's Tables II and III:
// segmentation error E, Hausdorff of both trackers, their times, per-marker error) and the per-frame
// CSV (docs/vision.md, "eval").
#include <string>

#include <nlohmann/json.hpp>

#include "vision/contour_tracker.h"
#include "vision/dataset_evaluation.h"
#include "vision/track_recording.h"

namespace softbench::vision {

// Milliseconds per frame of `seconds` spent over `frames` frames; 0 without frames.
double MsPerFrame(double seconds, long frames);

// A tracker's stage times: first frame, the two GNGs, per frame and per motion frame, in ms, and
// the frame counts (fitted, held, lost).
nlohmann::json TrackerTimesToJson(const TrackerTimes& times);

// The report of `eval` on dataset `dataset`; `ng_source` names where the NG track came from (a
// track file, or "softbench ng tracker"). Values never measured are null.
nlohmann::json EvaluationToJson(const DatasetEvaluation& evaluation, const std::string& dataset,
                                const std::string& ng_source);

// Chan-Vese's fit time over NG's, both on the same frames; NaN when Chan-Vese did not run, the NG
// track was given (no NG times) or NG took no time.
double FitTimeRatio(const DatasetEvaluation& evaluation);

// One row per frame evaluated: frame, exact and tracked parts, the Hausdorff of NG, Chan-Vese and the
// segmentation alone, node order swaps, per-marker mean; empty cells where nothing was measured.
std::string PerFrameCsv(const DatasetEvaluation& evaluation);

// The table `eval` prints (the paper's Tables II and III): E of both segmentations, Hausdorff, times,
// lost frames and swaps of both trackers, per-marker and per-grid-point error; "-" where nothing was
// measured, never "nan".
std::string EvaluationTable(const DatasetEvaluation& evaluation, const std::string& dataset_name);

// What `track` prints after writing `track_file`: frames and nodes, O_c, frame counts, stage times.
std::string TrackSummary(const RecordingTrack& result, const std::string& track_file, const std::string& method);

}  // namespace softbench::vision
