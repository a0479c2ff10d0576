// What eval writes of an evaluation (vision/evaluation_report.h), on hand-made results: values never
// measured are null in the JSON and empty in the per-frame CSV, never 0 or "nan"; the times of a
// given track are left out; the fit-time ratio needs both trackers' times.
#include "vision/evaluation_report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace softbench::vision {
namespace {

DatasetEvaluation TwoFrames() {
  DatasetEvaluation ev;
  ev.info.object = "round_ball";
  ev.info.width = 160;
  ev.info.height = 120;
  ev.frames = 2;
  ev.ng.AddHausdorff(2.0, 100.0);
  ev.per_frame = {{0, 1, 1, 1.5, NAN, 0.5, 0, 0.25}, {1, 2, 1, NAN, NAN, NAN, 3, NAN}};
  return ev;
}

TEST(EvaluationReportTest, PerFrameCsvLeavesUnmeasuredCellsEmpty) {
  EXPECT_EQ(PerFrameCsv(TwoFrames()),
            "frame,exact_parts,tracked_parts,hausdorff_ng_px,hausdorff_chan_vese_px,hausdorff_segmentation_px,swaps,"
            "marker_mean_px\n"
            "0,1,1,1.500000,,0.500000,0,0.250000\n"
            "1,2,1,,,,3,\n");
}

TEST(EvaluationReportTest, JsonHasNullsForWhatWasNotMeasuredAndNoTimesForAGivenTrack) {
  DatasetEvaluation ev = TwoFrames();
  ev.given_track = true;
  ev.markers = MarkerScore{};
  ev.markers->mean_px = NAN;
  const nlohmann::json j = EvaluationToJson(ev, "/data/ds", "/data/ds/track.csv");
  EXPECT_EQ(j["dataset"], "/data/ds");
  EXPECT_EQ(j["tracking"]["ng"]["source"], "/data/ds/track.csv");
  EXPECT_DOUBLE_EQ(j["tracking"]["ng"]["hausdorff_mean_px"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["tracking"]["ng"]["hausdorff_mean_normalized"].get<double>(), 0.02);
  EXPECT_FALSE(j["tracking"]["ng"].contains("times"));
  EXPECT_FALSE(j["tracking"].contains("chan_vese"));
  EXPECT_TRUE(j["markers"]["mean_px"].is_null());
  EXPECT_FALSE(j.contains("grid_markers"));
}

TEST(EvaluationReportTest, FitTimeRatioNeedsBothTrackersTimes) {
  DatasetEvaluation ev = TwoFrames();
  EXPECT_TRUE(std::isnan(FitTimeRatio(ev))) << "no Chan-Vese";
  ev.chan_vese = TrackingScore{};
  ev.chan_vese_times.fit_s = 3.0;
  EXPECT_TRUE(std::isnan(FitTimeRatio(ev))) << "NG took no time";
  ev.ng_times.fit_s = 0.5;
  EXPECT_DOUBLE_EQ(FitTimeRatio(ev), 6.0);
  EXPECT_DOUBLE_EQ(EvaluationToJson(ev, "d", "softbench ng tracker")["tracking"]["fit_time_ratio_chan_vese_over_ng"]
                       .get<double>(),
                   6.0);
  ev.given_track = true;
  EXPECT_TRUE(std::isnan(FitTimeRatio(ev))) << "a given track has no NG times";
}

TEST(EvaluationReportTest, TimesPerFrameCountTheFirstFrameApart) {
  TrackerTimes t;
  t.frames = 11;
  t.fitted = 6;
  t.lost = 0;
  t.first_frame_s = 0.1;
  t.fit_s = 0.05;
  t.motion_s = 0.01;
  const nlohmann::json j = TrackerTimesToJson(t);
  EXPECT_DOUBLE_EQ(j["first_frame_ms"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j["fit_ms_per_motion_frame"].get<double>(), 10.0);  // 50 ms over the 5 fitted after frame 0
  EXPECT_DOUBLE_EQ(j["motion_ms_per_frame"].get<double>(), 1.0);       // 10 ms over the 10 later frames
  EXPECT_DOUBLE_EQ(MsPerFrame(1.0, 0), 0.0);
}

}  // namespace
}  // namespace softbench::vision
