// The tracker settings' one description (vision/tracker_settings.h): the JSON form reads what it
// writes, checks each setting's range and choices as the flags do, and refuses unknown names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/common/matchers.h"
#include "vision/tracker_settings.h"

namespace softbench::vision {
namespace {

TrackerSettings FromText(const std::string& text) {
  const nlohmann::json j = ParseJson(text, "suite.json");
  return TrackerSettingsFromJson(JsonFields(j, "suite.json", "tracker"));
}

TEST(TrackerSettingsTest, JsonReadsBackWhatItWrites) {
  TrackerSettings s;
  s.roi = "1,2,30,40";
  s.grid = "on";
  s.node_spacing = 4.5;
  s.max_nodes = 120;
  s.ng_epochs = 3;
  s.close = 0;
  s.node_order = "off";
  s.realign = 0.5;
  s.seed = 7;
  const nlohmann::json j = TrackerSettingsToJson(s);
  EXPECT_EQ(j.dump(), R"({"close":0,"grid":"on","max_nodes":120,"ng_epochs":3,"node_order":"off","node_spacing":4.5,)"
                      R"("project_nodes":"on","realign":0.5,"roi":"1,2,30,40","seed":7})");
  const TrackerSettings back = TrackerSettingsFromJson(JsonFields(j, "back.json"));
  EXPECT_EQ(TrackerSettingsToJson(back), j);
  EXPECT_EQ(back.roi, s.roi);
  EXPECT_EQ(back.node_spacing, s.node_spacing);
  EXPECT_EQ(back.close, s.close);
  EXPECT_FALSE(back.median.has_value());  // not given: the library default stays
}

TEST(TrackerSettingsTest, JsonChecksRangesChoicesAndNames) {
  EXPECT_THAT([] { FromText(R"({"ng_epochs": 0})"); },
              ThrowsMessage<InputError>(HasSubstr("suite.json: tracker.ng_epochs = 0, expected an integer in [1, 100000]")));
  EXPECT_THAT([] { FromText(R"({"node_spacing": "wide"})"); },
              ThrowsMessage<InputError>(HasSubstr("tracker.node_spacing = \"wide\", expected a number in [0, 10000]")));
  EXPECT_THAT([] { FromText(R"({"grid": "yes"})"); },
              ThrowsMessage<InputError>(HasSubstr("tracker.grid = \"yes\", expected auto, on or off")));
  EXPECT_THAT([] { FromText(R"({"ng_epoch": 3})"); },
              ThrowsMessage<InputError>(HasSubstr("unknown field tracker.ng_epoch, expected one of arc_weight, close")));
  // Text settings are parsed as the flags' are, and named.
  EXPECT_THAT([] { FromText(R"({"roi": "1,2,3"})"); },
              ThrowsMessage<InputError>(HasSubstr("suite.json: tracker: --roi = '1,2,3'")));
}

}  // namespace
}  // namespace softbench::vision
