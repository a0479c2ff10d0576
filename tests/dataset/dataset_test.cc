#include "dataset/dataset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "common/atomic_output.h"
#include "common/error.h"
#include "tests/common/matchers.h"
#include "tests/dataset/state_csv_columns.h"

namespace softbench::dataset {
namespace {
namespace fs = std::filesystem;

fs::path TempFile(const std::string& name, const std::string& contents) {
  const fs::path p = fs::temp_directory_path() / ("softbench_dataset_test_" + name);
  WriteFileAtomically(p, contents);
  return p;
}

DatasetInfo ValidInfo() {
  DatasetInfo info;
  info.scene = info.object = "round_ball";
  info.fps = 30;
  info.width = 320;
  info.height = 240;
  info.frame_count = 3;
  info.intrinsics = {300, 300, 159.5, 119.5};
  return info;
}

TEST(DatasetTest, InfoRoundTrips) {
  const DatasetInfo info = ValidInfo();
  const DatasetInfo back = ReadInfo(TempFile("info.json", InfoToJson(info)));
  EXPECT_EQ(back.object, "round_ball");
  EXPECT_EQ(back.width, 320);
  EXPECT_DOUBLE_EQ(back.intrinsics.cx, 159.5);
}

TEST(DatasetTest, InfoValidationListsEveryProblem) {
  DatasetInfo info = ValidInfo();
  info.fps = 0;
  info.width = -3;
  EXPECT_THAT([&] { info.Validate("d/dataset.json"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("d/dataset.json:"),
                                              HasSubstr("fps = 0"),
                                              HasSubstr("width = -3"))));
}

TEST(DatasetTest, InfoRejectsOtherVersionAndBadJson) {
  EXPECT_THROW(ReadInfo(TempFile("bad.json", "{\"format\": 1")), InputError);
  EXPECT_THAT([&] { ReadInfo(TempFile("v2.json", "{\"format\":\"softbench-dataset\",\"version\":2}")); },
              ThrowsMessage<InputError>(HasSubstr("version = 2, expected 1")));
}

TEST(DatasetTest, SensorsRoundTripAndCheckFrames) {
  std::vector<SensorSample> s(2);
  s[1].frame = 1;
  s[1].finger_counts = {1200, 1300, 1250};
  s[1].strain_counts = {204, 160, 171};
  const auto back = ReadSensors(TempFile("s.csv", SensorsToCsv(s)), 2);
  EXPECT_DOUBLE_EQ(back[1].strain_counts[2], 171);
  EXPECT_THAT([&] { ReadSensors(TempFile("s3.csv", SensorsToCsv(s)), 3); },
              ThrowsMessage<InputError>(HasSubstr("expected 3 rows, got 2")));
  EXPECT_THROW(ReadSensors(TempFile("gap.csv", "frame,time_s,p1,p2,p3,spread,f1,f2,f3\n1,0,0,0,0,0,0,0,0\n")),
               InputError);
}

TEST(DatasetTest, ContoursAndMarkersRoundTrip) {
  std::vector<std::vector<Point2>> c = {{{1, 2}, {3, 4}}, {}, {{5, 6}}};
  const auto back = ReadContours(TempFile("c.csv", ContoursToCsv(c)), 3);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].size(), 2u);
  EXPECT_TRUE(back[1].empty());
  std::vector<std::vector<LabeledPoint>> m = {{{7, {1.5, 2.5}, false}}};
  const auto mb = ReadLabeledPoints(TempFile("m.csv", LabeledPointsToCsv(m)), 1);
  EXPECT_EQ(mb[0][0].id, 7);
  EXPECT_FALSE(mb[0][0].visible);
  EXPECT_THROW(ReadContours(TempFile("c5.csv", "frame,x,y\n5,1,1\n"), 3), InputError);
}

TEST(DatasetTest, MarkersKeepTheirOnOutlineFlagAndOlderFilesReadAsVisible) {
  std::vector<std::vector<LabeledPoint>> m = {{{0, {1, 1}, true, true}, {1, {2, 2}, true, false}, {2, {3, 3}, false, false}}};
  const std::string csv = LabeledPointsToCsv(m, true);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "frame,id,x,y,visible,on_outline");
  const auto back = ParseLabeledPoints(csv, "m.csv", 1);
  ASSERT_EQ(back[0].size(), 3u);
  EXPECT_TRUE(back[0][0].on_outline);
  EXPECT_FALSE(back[0][1].on_outline);
  EXPECT_TRUE(back[0][1].visible);
  const auto old = ParseLabeledPoints("frame,id,x,y,visible\n0,0,1,1,1\n0,1,2,2,0\n", "old.csv", 1);
  EXPECT_TRUE(old[0][0].on_outline);
  EXPECT_FALSE(old[0][1].on_outline);
  EXPECT_THROW(ParseLabeledPoints("frame,id,x,y,visible,on_outline\n0,0,1,1,1,nan\n", "m.csv", 1), InputError);
}

TEST(DatasetTest, StateRoundTrips) {
  std::vector<StateSample> s(1);
  s[0].contact_force_N = {1, 2, 3};
  s[0].motion = true;
  s[0].breakaway = {0, 1, 0};
  const auto back = ReadState(TempFile("st.csv", StateToCsv(s)), 1);
  EXPECT_DOUBLE_EQ(back[0].contact_force_N[2], 3);
  EXPECT_TRUE(back[0].motion);
  EXPECT_EQ(back[0].breakaway[1], 1);
}

std::vector<StateSample> StateWithContacts() {
  std::vector<StateSample> s(2);
  s[0].has_object_contacts = true;  // a file has the contact columns only when every row has them
  s[1].frame = 1;
  s[1].has_object_contacts = true;
  s[1].contact_point_m = {{{0.01, -0.02, 0.05}, {-0.03, 0.0125, 0.04}, {0.04, 0.001, 0.045}}};
  s[1].contact_px = {{{80.25, 60.5}, {40, 71.125}, {120.5, 59}}};
  s[1].finger_object_force_N = {1.5, 0, 2.25};
  s[1].palm_force_N = 0.75;
  return s;
}

TEST(DatasetTest, StateObjectContactsRoundTrip) {
  const std::string csv = StateToCsv(StateWithContacts());
  EXPECT_THAT(csv, HasSubstr(",motion,contact1_x_m,contact1_y_m,contact1_z_m,contact1_u_px,contact1_v_px,"
                             "finger1_object_force_N,contact2_x_m,"));
  EXPECT_THAT(csv, HasSubstr(",finger3_object_force_N,palm_force_N\n"));
  const auto back = ReadState(TempFile("contacts.csv", csv), 2);
  EXPECT_TRUE(back[1].has_object_contacts);
  EXPECT_DOUBLE_EQ(back[1].contact_point_m[1][1], 0.0125);
  EXPECT_DOUBLE_EQ(back[1].contact_point_m[2][2], 0.045);
  EXPECT_DOUBLE_EQ(back[1].contact_px[1].y, 71.125);
  EXPECT_DOUBLE_EQ(back[1].contact_px[2].x, 120.5);
  EXPECT_DOUBLE_EQ(back[1].finger_object_force_N[2], 2.25);
  EXPECT_DOUBLE_EQ(back[1].palm_force_N, 0.75);
  EXPECT_EQ(StateToCsv(back), csv);
}

TEST(DatasetTest, StateWithoutContactColumnsStillReads) {
  const std::string old = StateCsvBeforeContacts(StateToCsv(StateWithContacts()));
  ASSERT_THAT(old, ::testing::StartsWith("frame,time_s,"));
  ASSERT_THAT(old, ::testing::Not(HasSubstr("contact")));
  const auto back = ReadState(TempFile("old_state.csv", old), 2);
  EXPECT_FALSE(back[1].has_object_contacts);
  EXPECT_DOUBLE_EQ(back[1].palm_force_N, 0);
  EXPECT_DOUBLE_EQ(back[1].finger_object_force_N[0], 0);
  EXPECT_DOUBLE_EQ(back[1].contact_px[0].x, 0);
}

TEST(DatasetTest, StateContactColumnsAreChecked) {
  const std::string csv = StateToCsv(StateWithContacts());
  const auto with_cell = [&](const std::string& column, const std::string& value) {
    const std::string header = csv.substr(0, csv.find('\n'));
    const int index = static_cast<int>(std::count(header.begin(), header.begin() + header.find(column), ','));
    std::string out = header + "\n";
    std::istringstream rows(csv.substr(header.size() + 1));
    for (std::string line; std::getline(rows, line);) {
      std::vector<std::string> cells;
      std::istringstream split(line);
      for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
      cells[index] = value;
      for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
      out += "\n";
    }
    return out;
  };
  EXPECT_THAT([&] { ParseState(with_cell("contact2_u_px", "nan"), "truth/state.csv"); },
              ThrowsMessage<InputError>(HasSubstr("truth/state.csv line 2: column contact2_u_px = 'nan', expected a finite number")));
  EXPECT_THAT([&] { ParseState(with_cell("palm_force_N", "inf"), "truth/state.csv"); },
              ThrowsMessage<InputError>(HasSubstr("truth/state.csv line 2: column palm_force_N = 'inf'")));
  EXPECT_THAT([&] { ParseState(with_cell("finger3_object_force_N", "-0.5"), "truth/state.csv"); },
              ThrowsMessage<InputError>(HasSubstr("truth/state.csv line 2: column finger3_object_force_N = -0.5, expected >= 0")));
  // Some of the contact columns but not all: a damaged file, not an old one.
  EXPECT_THAT([&] { ParseState(FirstCsvColumns(csv, kStateColumnsBeforeContacts + 3), "truth/state.csv"); },
              ThrowsMessage<InputError>(HasSubstr("truth/state.csv: missing column 'contact1_u_px'")));
}

TEST(DatasetTest, TrackRoundTripsWithLostFrames) {
  Track track;
  track.node_count = 2;
  track.frames = {{TrackStatus::kFitted, {{1, 2}, {3, 4}}},
                  {TrackStatus::kLost, {}},
                  {TrackStatus::kHeld, {{1, 2}, {3, 4.5}}}};
  const Track back = ReadTrack(TempFile("track.csv", TrackToCsv(track)), 3);
  ASSERT_EQ(back.frames.size(), 3u);
  EXPECT_EQ(back.node_count, 2);
  EXPECT_EQ(back.frames[1].status, TrackStatus::kLost);
  EXPECT_TRUE(back.frames[1].nodes.empty());
  EXPECT_DOUBLE_EQ(back.frames[2].nodes[1].y, 4.5);
}

TEST(DatasetTest, TrackRejectsChangingNodeCountAndNaNOnFittedFrames) {
  EXPECT_THAT([&] { ReadTrack(TempFile("t2.csv", "frame,node,x,y\n0,0,1,1\n0,1,2,2\n1,0,1,1\n")); },
              ThrowsMessage<InputError>(HasSubstr("frame 1 has 1 nodes, expected 2")));
  EXPECT_THROW(ReadTrack(TempFile("t3.csv", "frame,node,x,y,status\n0,0,nan,1,0\n")), InputError);
}

// Each of these was an uncaught nlohmann type_error or an out-of-range float-to-int cast (found by
// tests/fuzz/fuzz_dataset and the bad-input table).
TEST(DatasetTest, InfoRejectsMistypedAndOutOfRangeFields) {
  const std::string head = R"({"format": "softbench-dataset", "version": 1, "object": "o", "fps": 30, )";
  const struct {
    std::string json, message;
  } cases[] = {
      {head + R"("width": 16, "height": 12, "frame_count": 2, "scene": 5})", "d.json: scene = 5, expected a string"},
      {head + R"("width": 16, "height": 12, "frame_count": 2, "calibration": [1]})",
       "d.json: calibration = [1], expected a JSON object"},
      {head + R"("width": 1e20, "height": 12, "frame_count": 2})", "d.json: width = 1e+20, expected an integer"},
      {head + R"("width": 16.5, "height": 12, "frame_count": 2})", "d.json: width = 16.5, expected an integer"},
      {head + R"("width": 16, "height": 12, "frame_count": 2, "seed": -1})", "d.json: seed = -1, expected an integer in [0, "},
      {head + R"("width": 16, "height": 12, "frame_count": 2000000000})", "frame_count = 2000000000, expected 1..10000000"},
  };
  for (const auto& c : cases) {
    try {
      ParseInfo(c.json, "d.json");
      ADD_FAILURE() << c.json;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.message));
    }
  }
}

TEST(DatasetTest, CsvIdsAndFramesMustFitAnInt) {
  EXPECT_THROW(ParseLabeledPoints("frame,id,x,y,visible\n0,1e300,1,1,1\n", "m.csv", 2), InputError);
  EXPECT_THROW(ParseTrack("frame,node,x,y\n0,1e300,1,1\n", "t.csv"), InputError);
  EXPECT_THROW(ParseSensors("frame,time_s,p1,p2,p3,spread,f1,f2,f3\n1e300,0,0,0,0,0,0,0,0\n", "s.csv"), InputError);
}

}  // namespace
}  // namespace softbench::dataset

namespace softbench::dataset {
namespace {

TEST(DatasetTest, TrackCoordinatesBeyondTenImageSizesAreRejectedWithTheLine) {
  const std::string header = "frame,node,x,y\n";
  const ImageSize image{160, 120};
  EXPECT_NO_THROW(ParseTrack(header + "0,0,-1600,1200\n", "t.csv", -1, image));
  EXPECT_THAT([&] { ParseTrack(header + "0,0,1e30,1\n", "t.csv", -1, image); },
              ThrowsMessage<InputError>(HasSubstr("t.csv line 2: x = 1e+30, expected within +-1600 px")));
  EXPECT_THAT([&] { ParseTrack(header + "0,0,1,1\n0,1,1,1201\n", "t.csv", -1, image); },
              ThrowsMessage<InputError>(HasSubstr("t.csv line 3: y = 1201, expected within +-1200 px")));
  // Without an image size, the absolute bound (float -> int conversions stay defined).
  EXPECT_NO_THROW(ParseTrack(header + "0,0,5000,1\n", "t.csv"));
  EXPECT_THROW(ParseTrack(header + "0,0,1e30,1\n", "t.csv"), InputError);
}

TEST(DatasetTest, AbsurdSensorCountsAreRejectedWithTheLine) {
  const std::string header = "frame,time_s,p1,p2,p3,spread,f1,f2,f3\n";
  EXPECT_NO_THROW(ParseSensors(header + "0,0,1200,1300,1250,0,204,160,171\n", "s.csv"));
  EXPECT_THAT([&] { ParseSensors(header + "0,0,1200,1300,1250,0,204,160,1e30\n", "s.csv"); },
              ThrowsMessage<InputError>(HasSubstr("s.csv line 2: column f3 = 1e+30, expected within +-2147483648 counts")));
  EXPECT_THAT([&] { ParseSensors(header + "0,0,-3e9,1300,1250,0,204,160,171\n", "s.csv"); },
              ThrowsMessage<InputError>(HasSubstr("column p1 = -3000000000")));
}

TEST(DatasetTest, DeeplyNestedDatasetJsonIsRejectedWithoutCrashing) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_THAT([&] { ParseInfo("{\"format\": " + deep + "}", "dataset.json"); },
              ThrowsMessage<InputError>(HasSubstr("dataset.json: JSON nested deeper than 64 levels")));
}

}  // namespace
}  // namespace softbench::dataset
