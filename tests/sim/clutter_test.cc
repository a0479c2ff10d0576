// Clutter on the table (sim/scene.h DistractorSpec, AddClutter): the scene file's distractors are
// read and checked, --clutter's four lie in the frame's corners clear of the object, and the MJCF gets
// one contact-free geom per distractor and the cloth texture; a scene without clutter gets neither.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/atomic_output.h"
#include "common/error.h"
#include "sim/mjcf_builder.h"
#include "sim/scene.h"

namespace softbench::sim {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

std::string Shipped() { return ReadFile(DefaultScenesDir() / "round_ball.json"); }

std::string WithBackground(const std::string& background) {
  const std::string s = Shipped();
  return "{\"background\": " + background + ", " + s.substr(s.find('{') + 1);
}

TEST(ClutterTest, SceneFileDistractorsAreReadAndChecked) {
  const Scene s = ParseScene(WithBackground(R"({"texture": "cloth", "distractors": [
      {"shape": "cylinder", "color": [0.1, 0.6, 0.2], "position_m": [0.08, 0.05], "size_m": [0.01, 0.01, 0.004]}]})"),
                             "t.json");
  ASSERT_EQ(s.background.distractors.size(), 1u);
  EXPECT_EQ(s.background.distractors[0].shape, "cylinder");
  EXPECT_EQ(s.background.texture, "cloth");
  EXPECT_THAT([] { ParseScene(WithBackground(R"({"distractors": [{"shape": "cone"}]})"), "t.json"); },
              ThrowsMessage<InputError>(HasSubstr("background.distractors[0].shape = 'cone', expected box, cylinder or sphere")));
  EXPECT_THAT([] { ParseScene(WithBackground(R"({"texture": "marble"})"), "t.json"); },
              ThrowsMessage<InputError>(HasSubstr("background.texture = 'marble', expected plain or cloth")));
  EXPECT_THAT([] { ParseScene(WithBackground(R"({"distractors": [{"colour": [1, 0, 0]}]})"), "t.json"); },
              ThrowsMessage<InputError>(HasSubstr("unknown field background.distractors[0].colour")));
}

TEST(ClutterTest, ClutterPresetPutsFourDistractorsInTheFramesCornersClearOfTheObject) {
  Scene s = ParseScene(Shipped(), "round_ball.json");
  AddClutter(&s);
  s.Validate("round_ball with clutter");
  ASSERT_EQ(s.background.distractors.size(), 4u);
  const double half_h = (0.049 + s.camera.height_m) * std::tan(0.5 * s.camera.fovy_deg * M_PI / 180);
  for (const DistractorSpec& d : s.background.distractors) {
    const double dx = std::abs(d.position_m[0] - s.object.position_m[0]);
    const double dy = std::abs(d.position_m[1] - s.object.position_m[1]);
    EXPECT_LT(dy + d.size_m[0], half_h) << "in view";
    EXPECT_GT(std::hypot(dx, dy), s.object.size_m[0] + 0.01) << "clear of the object";
  }
  const std::string mjcf = BuildSceneMjcf(s, "hand.xml");
  EXPECT_THAT(mjcf, HasSubstr("name=\"distractor3\""));
  EXPECT_THAT(mjcf, HasSubstr("texture=\"cloth\""));
  const std::string plain = BuildSceneMjcf(ParseScene(Shipped(), "round_ball.json"), "hand.xml");
  EXPECT_THAT(plain, Not(HasSubstr("distractor")));
  EXPECT_THAT(plain, Not(HasSubstr("cloth")));
}

}  // namespace
}  // namespace softbench::sim
