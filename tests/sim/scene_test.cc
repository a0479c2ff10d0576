#include "sim/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace softbench::sim {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Message(const std::string& json) {
  try {
    ParseScene(json, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneTest, EveryShippedSceneLoads) {
  const std::vector<std::string> names = ListScenes(DefaultScenesDir());
  EXPECT_EQ(names, (std::vector<std::string>{"green_sponge", "long_blue_sponge", "orange_sponge", "oval_ball",
                                             "round_ball", "round_ball_fixtured", "yellow_sponge"}));
  for (const std::string& name : names) {
    const Scene s = LoadScene(ResolveScene(name, DefaultScenesDir()));
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(name.rfind(s.object.name, 0), 0u) << "a scene is named after its object (variants add a suffix)";
    EXPECT_FALSE(s.script.cycles.empty());
  }
}

TEST(SceneTest, PaperObjectsHaveTheirGridsAndTheBallIsNotSynchronised) {
  EXPECT_TRUE(LoadScene(ResolveScene("green_sponge", DefaultScenesDir())).object.grid);
  EXPECT_TRUE(LoadScene(ResolveScene("orange_sponge", DefaultScenesDir())).object.grid);
  EXPECT_FALSE(LoadScene(ResolveScene("yellow_sponge", DefaultScenesDir())).object.grid);
  EXPECT_FALSE(LoadScene(ResolveScene("round_ball", DefaultScenesDir())).script.synchronized);
  EXPECT_TRUE(LoadScene(ResolveScene("oval_ball", DefaultScenesDir())).script.synchronized);
}

TEST(SceneTest, ForceLevelsVaryBetweenCycles) {
  for (const std::string& name : ListScenes(DefaultScenesDir())) {
    const Scene s = LoadScene(ResolveScene(name, DefaultScenesDir()));
    ASSERT_GE(s.script.cycles.size(), 2u) << name;
    EXPECT_NE(s.script.cycles[0].peak_deg, s.script.cycles[1].peak_deg) << name;
  }
}

TEST(SceneTest, SensorPresetsSetTheGaugeAndFieldsBesideThemOverride) {
  const std::string object = R"("object": {"name": "x", "shape": "ellipsoid", "size_m": [0.04, 0.04, 0.04]},
                                "script": {"cycles": [{"peak_deg": 20}]})";
  const Scene paper = ParseScene("{" + object + "}", "a.json");
  EXPECT_EQ(paper.sensors.preset, "bh8-262");
  EXPECT_EQ(paper.sensors.strain_max_counts, 255);
  EXPECT_EQ(paper.sensors.encoder_counts_per_rev, 360);
  const Scene wide = ParseScene("{" + object + R"(, "sensors": {"preset": "bh8-280", "strain_noise_counts": 0}})", "b.json");
  EXPECT_EQ(wide.sensors.strain_offset_counts, 2000);
  EXPECT_EQ(wide.sensors.strain_max_counts, 4095);
  EXPECT_EQ(wide.sensors.encoder_counts_per_rev, 4096);
  EXPECT_EQ(wide.sensors.strain_noise_counts, 0);
  EXPECT_THAT(Message("{" + object + R"(, "sensors": {"preset": "bh8-999"}})"),
              HasSubstr("bad.json: sensors.preset = 'bh8-999', expected bh8-262 or bh8-280"));
  EXPECT_THAT(Message("{" + object + R"(, "hand": {"stall_torque_Nm": 0.1}})"),
              HasSubstr("bad.json: hand.stall_torque_Nm = 0.1, expected in (breakaway_torque_Nm, 10] N.m"));
}

TEST(SceneTest, AMaterialTargetNeedsItsSourceAndSaneValues) {
  const std::string head = R"({"script": {"cycles": [{"peak_deg": 20}]}, "object": {"name": "x", "shape": "ellipsoid",
                              "size_m": [0.04, 0.04, 0.04], "target": )";
  EXPECT_EQ(Message(head + R"({"youngs_modulus_kPa": 30, "poisson_ratio": 0.3, "source": "a book"}}})"), "");
  EXPECT_THAT(Message(head + R"({"youngs_modulus_kPa": 30, "poisson_ratio": 0.3}}})"),
              HasSubstr("bad.json: object.target.source is empty, expected the published data it comes from"));
  EXPECT_THAT(Message(head + R"({"youngs_modulus_kPa": -3, "poisson_ratio": 0.3, "source": "s"}}})"),
              HasSubstr("object.target.youngs_modulus_kPa = -3, expected in [0.1, 100000] kPa"));
  EXPECT_THAT(Message(head + R"({"youngs_modulus_kPa": 30, "poisson_ratio": 0.7, "source": "s"}}})"),
              HasSubstr("object.target.poisson_ratio = 0.7, expected in [0, 0.5)"));
  EXPECT_THAT(Message(head + R"({"youngs_modulus_kPa": 30, "poisson_ratio": 0.3, "source": "s", "colour": 1}}})"),
              HasSubstr("object.target.colour"));
}

TEST(SceneTest, MalformedJsonNamesTheFile) {
  EXPECT_THAT(Message("{\"object\": "), HasSubstr("bad.json: not valid JSON"));
}

TEST(SceneTest, ImpossibleValuesNameTheField) {
  const std::string base = R"({"object": {"name": "x", "shape": "ellipsoid", "size_m": [0.04, 0.04, 0.04]},
                              "script": {"cycles": [{"peak_deg": 20}]}})";
  EXPECT_EQ(Message(base), "");
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [-0.04, 0.04, 0.04]}, "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("bad.json: object.size_m[0] = -0.04, expected in (0.005, 0.15] m"));
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "render": {"fps": 0}, "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("render.fps = 0, expected in [1, 240]"));
  EXPECT_THAT(Message(R"({"object": {"name": "x", "shape": "torus", "size_m": [0.04, 0.04, 0.04]}, "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("object.shape = 'torus', expected ellipsoid, box or cylinder"));
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "render": {"width": 1920}, "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("render.width = 1920, expected 16..640"));
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "solver_iterations": 5, "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("solver_iterations = 5, expected in [10, 200]"));
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "solver_tolerance": 0.01, "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("solver_tolerance = 0.01, expected in [1e-10, 1e-3]"));
}

TEST(SceneTest, TimeConstantsBelowTwoTimestepsAreRejected) {
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04], "coupling_timeconst_s": 0.001},
                          "script": {"cycles": [{"peak_deg": 20}]}})"),
              HasSubstr("object.coupling_timeconst_s = 0.001, expected >= 2 * timestep_s"));
}

TEST(SceneTest, UnknownFieldsAndWrongTypesAreErrors) {
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04], "colour": [1, 0, 0]}})"),
              HasSubstr("bad.json: unknown field object.colour"));
  EXPECT_THAT(Message(R"({"render": {"fps": "fast"}})"), HasSubstr("render.fps = \"fast\", expected a number"));
}

TEST(SceneTest, ForceScaleIsValidatedAgainstTheJointRange) {
  EXPECT_EQ(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]},
                        "script": {"force_scale": 1.5, "cycles": [{"peak_deg": 40}]}})"), "");
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]},
                          "script": {"force_scale": 0, "cycles": [{"peak_deg": 40}]}})"),
              HasSubstr("bad.json: script.force_scale = 0, expected in (0, 2]"));
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]},
                          "script": {"force_scale": 2, "cycles": [{"peak_deg": 80}]}})"),
              HasSubstr("script.cycles[0].peak_deg * finger_scale * force_scale = 160, expected <= 140 degrees"));
}

TEST(SceneTest, PedestalAndSkinInflateAreValidated) {
  const auto scene = [](const std::string& object_extra, const std::string& pedestal) {
    return R"({"object": {"name": "x", "size_m": [0.05, 0.04, 0.04])" + object_extra + "}" +
           (pedestal.empty() ? "" : ", \"pedestal\": " + pedestal) + R"(, "script": {"cycles": [{"peak_deg": 20}]}})";
  };
  EXPECT_EQ(Message(scene("", "")), "");
  EXPECT_EQ(Message(scene(", \"skin_inflate_m\": 0", R"({"height_m": 0.06, "radius_m": 0.03, "glue_radius_m": 0.02})")), "");
  const Scene s = ParseScene(scene("", R"({"height_m": 0.06, "radius_m": 0.03, "glue_radius_m": 0.02})"), "ok.json");
  EXPECT_TRUE(s.pedestal.enabled);
  EXPECT_DOUBLE_EQ(s.pedestal.height_m, 0.06);
  EXPECT_DOUBLE_EQ(s.object.skin_inflate_m, 0.0);  // absent: on the contact surface
  EXPECT_FALSE(ParseScene(scene("", ""), "ok.json").pedestal.enabled);
  EXPECT_THAT(Message(scene("", R"({"height_m": -0.06, "radius_m": 0.03})")),
              HasSubstr("bad.json: pedestal.height_m = -0.06, expected in [0.01, 0.2] m"));
  EXPECT_THAT(Message(scene("", R"({"radius_m": 0.03})")), HasSubstr("bad.json: pedestal.height_m = 0, expected in [0.01, 0.2] m"));
  EXPECT_THAT(Message(scene("", R"({"height_m": 0.06, "radius_m": 0.04})")),
              HasSubstr("bad.json: pedestal.radius_m = 0.04, expected in [0.005, 0.04) m (under the object"));
  EXPECT_THAT(Message(scene("", R"({"height_m": 0.06, "radius_m": 0.03, "glue_radius_m": 0.035})")),
              HasSubstr("bad.json: pedestal.glue_radius_m = 0.035, expected in [0, radius_m] m"));
  EXPECT_THAT(Message(scene("", R"({"height_m": 0.06, "radius_m": 0.03, "glue": 1})")),
              HasSubstr("bad.json: unknown field pedestal.glue"));
  EXPECT_THAT(Message(scene(", \"shape\": \"cylinder\"", R"({"height_m": 0.06, "radius_m": 0.03, "glue_radius_m": 0.02})")),
              HasSubstr("pedestal.glue_radius_m = 0.02, expected 0 for a cylinder"));
  EXPECT_THAT(Message(scene(", \"skin_inflate_m\": 0.02", "")),
              HasSubstr("bad.json: object.skin_inflate_m = 0.02, expected in [0, element_radius_m] m"));
  EXPECT_THAT(Message(scene(", \"skin_inflate_m\": -0.001", "")),
              HasSubstr("bad.json: object.skin_inflate_m = -0.001, expected in [0, element_radius_m] m"));
}

TEST(SceneTest, EmptyScriptIsRejected) {
  EXPECT_THAT(Message(R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}})"),
              HasSubstr("script.cycles is empty"));
}

TEST(SceneTest, UnknownSceneListsTheKnownOnes) {
  EXPECT_THAT([&] { ResolveScene("square_ball", DefaultScenesDir()); },
              ThrowsMessage<InputError>(HasSubstr("scene 'square_ball': unknown scene (known: green_sponge")));
}

TEST(SceneTest, ElementCountsFollowSizeOverSpacing) {
  ObjectSpec o;
  o.size_m = {0.05, 0.025, 0.01};
  o.element_spacing_m = 0.01;
  EXPECT_EQ(ElementCounts(o), (std::array<int, 3>{11, 6, 3}));
}

}  // namespace
}  // namespace softbench::sim
