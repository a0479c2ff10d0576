#include "sim/offscreen_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "sim/mujoco_errors.h"

namespace softbench::sim {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kHandGroup = 1;

// A world with one geom in the hand's group; `extra_asset` and `geom_attrs` vary what breaks the
// depth comparison behind the visible mask.
ModelPtr World(const std::string& geom_attrs, const std::string& extra_asset = "") {
  const std::string xml = "<mujoco><asset>" + extra_asset + "</asset><worldbody>"
                          "<geom name=\"finger\" type=\"box\" size=\"0.01 0.01 0.01\" group=\"1\" " +
                          geom_attrs + "/></worldbody></mujoco>";
  return CompileMjcf("world.xml", xml, {}, "test world");
}

TEST(RequireDepthComparableSceneTest, AcceptsOpaqueHandGeoms) {
  EXPECT_NO_THROW(RequireDepthComparableScene(World("rgba=\"0.2 0.2 0.2 1\"").get(), kHandGroup, "w"));
}

TEST(RequireDepthComparableSceneTest, RefusesATransparentHandGeom) {
  EXPECT_THAT([] { RequireDepthComparableScene(World("rgba=\"0.2 0.2 0.2 0.5\"").get(), kHandGroup, "w.xml"); },
              ThrowsMessage<SimulationError>(HasSubstr("w.xml: hand geom 0 is transparent")));
  // Through its material too, and only in the hand's group.
  const std::string glass = "<material name=\"glass\" rgba=\"1 1 1 0.3\"/>";
  EXPECT_THAT([&] { RequireDepthComparableScene(World("material=\"glass\"", glass).get(), kHandGroup, "w.xml"); },
              ThrowsMessage<SimulationError>(HasSubstr("is transparent")));
  EXPECT_NO_THROW(RequireDepthComparableScene(World("material=\"glass\"", glass).get(), 2, "w.xml"));
}

TEST(RequireDepthComparableSceneTest, RefusesASkyboxAndAReflectiveMaterial) {
  EXPECT_THAT([] {
                RequireDepthComparableScene(
                    World("", "<texture name=\"sky\" type=\"skybox\" builtin=\"flat\" width=\"8\" height=\"8\"/>").get(),
                    kHandGroup, "w.xml");
              },
              ThrowsMessage<SimulationError>(HasSubstr("w.xml: a skybox texture breaks the visible mask")));
  EXPECT_THAT([] {
                RequireDepthComparableScene(World("", "<material name=\"mirror\" reflectance=\"0.5\"/>").get(),
                                            kHandGroup, "w.xml");
              },
              ThrowsMessage<SimulationError>(HasSubstr("w.xml: a reflective material breaks the visible mask")));
}

}  // namespace
}  // namespace softbench::sim
