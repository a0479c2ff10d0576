#include "sim/barrett_hand.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/atomic_output.h"
#include "sim/hand_sensors.h"
#include "sim/model_loader.h"
#include "sim/mujoco_errors.h"

namespace softbench::sim {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The hand alone, or with a rigid post in front of F3's proximal link to block it.
ModelPtr HandWorld(bool block_f3) {
  std::string xml = std::string("<mujoco><include file=\"") + kHandModelFile + "\"/><worldbody>";
  if (block_f3) xml += R"(<geom name="post" type="box" size="0.01 0.005 0.02" pos="0 0.035 0.08"/>)";
  xml += "</worldbody></mujoco>";
  return CompileMjcf("world.xml", xml, {{kHandModelFile, ReadFile(DefaultModelsDir() / kHandModelFile)}}, "test world");
}

// Closes every finger to `proximal_rad` worth of motor travel and runs for `seconds`.
void Close(mjModel* m, mjData* d, BarrettHand& hand, double proximal_rad, double seconds) {
  const double motor = proximal_rad * hand.params().proximal_ratio;
  while (d->time < seconds) {
    hand.SetTargets({motor, motor, motor}, 0);
    hand.ApplyControl(m, d);
    mj_step(m, d);
    ThrowOnMujocoWarnings(d, "hand test");
  }
}

TEST(BarrettHandTest, ModelCompilesWithoutWarnings) {
  // CompileMjcf throws on any compiler warning.
  ModelPtr m = HandWorld(false);
  EXPECT_EQ(m->nu, 7);
  EXPECT_EQ(m->neq, 4);  // the spread coupling and the three worm-gear locks
  EXPECT_TRUE(m->eq_active[0]);
  for (int i = 1; i < 4; ++i) EXPECT_FALSE(m->eq_active[i]) << "a worm-gear lock is on before any breakaway";
}

TEST(BarrettHandTest, FreeFingerDistalFollowsProximalOverThree) {
  ModelPtr m = HandWorld(false);
  DataPtr d(mj_makeData(m.get()));
  BarrettHand hand(m.get(), HandParameters{});
  Close(m.get(), d.get(), hand, 0.6, 1.5);
  for (int f = 0; f < 3; ++f) {
    EXPECT_NEAR(hand.ProximalAngle(d.get(), f), 0.6, 0.02) << f;
    // 1/93.75 − 1/125 = 1/375 of the motor: a third of the proximal angle (Barrett ratios).
    EXPECT_NEAR(hand.DistalAngle(d.get(), f), 0.2, 0.01) << f;
    EXPECT_FALSE(hand.drive(f).broken_away) << f;
  }
  EXPECT_NEAR(hand.params().DistalRelativeRatio(), 375.0, 1e-9);
}

TEST(BarrettHandTest, EncoderCountsFollowTheMotor) {
  ModelPtr m = HandWorld(false);
  DataPtr d(mj_makeData(m.get()));
  BarrettHand hand(m.get(), HandParameters{});
  Close(m.get(), d.get(), hand, 0.5, 1.5);
  SensorSpec spec;
  SensorModel sensors(spec, 1);
  const double counts = sensors.EncoderCounts(hand.FingerMotorAngles(d.get())[0]);
  EXPECT_NEAR(counts, hand.ProximalAngle(d.get(), 0) * 125 * 4096 / (2 * M_PI), 1.0);
}

TEST(BarrettHandTest, BlockedProximalBreaksAwayAndOnlyTheDistalKeepsClosing) {
  ModelPtr m = HandWorld(true);
  DataPtr d(mj_makeData(m.get()));
  HandParameters p;
  p.breakaway_torque_Nm = 0.2;
  BarrettHand hand(m.get(), p);
  Close(m.get(), d.get(), hand, 0.35, 1.2);
  ASSERT_TRUE(hand.drive(2).broken_away);
  const double proximal_at_break = hand.ProximalAngle(d.get(), 2);
  const double distal_at_break = hand.DistalAngle(d.get(), 2);
  Close(m.get(), d.get(), hand, 0.6, 2.5);
  // The worm gear holds the proximal link where it stopped while the distal link closes round the post.
  EXPECT_NEAR(hand.ProximalAngle(d.get(), 2), proximal_at_break, 0.002);
  EXPECT_GT(hand.DistalAngle(d.get(), 2), distal_at_break + 0.1);
  // The unblocked fingers stay coupled.
  EXPECT_FALSE(hand.drive(0).broken_away);
  EXPECT_NEAR(hand.DistalAngle(d.get(), 0), hand.ProximalAngle(d.get(), 0) / 3, 0.01);
  // Opening re-engages the clutch and frees the proximal link again.
  Close(m.get(), d.get(), hand, 0.0, 4.0);
  EXPECT_FALSE(hand.drive(2).broken_away);
  EXPECT_LT(hand.ProximalAngle(d.get(), 2), 0.05);
}

TEST(BarrettHandTest, SpreadMovesF1AndF2Symmetrically) {
  ModelPtr m = HandWorld(false);
  DataPtr d(mj_makeData(m.get()));
  BarrettHand hand(m.get(), HandParameters{});
  hand.ResetSpread(m.get(), d.get(), 1.0 * 17.5);
  for (int i = 0; i < 200; ++i) {
    hand.SetTargets({0, 0, 0}, 1.0 * 17.5);
    hand.ApplyControl(m.get(), d.get());
    mj_step(m.get(), d.get());
  }
  const int f1 = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "f1_spread")];
  const int f2 = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "f2_spread")];
  EXPECT_NEAR(d->qpos[f1], 1.0, 0.01);
  EXPECT_NEAR(d->qpos[f2], d->qpos[f1], 1e-3);
}

TEST(BarrettHandTest, StrainCountsAreQuantisedClampedAndCalibrated) {
  SensorSpec spec;
  spec.strain_noise_counts = 0;
  SensorModel sensors(spec, 7);
  EXPECT_EQ(sensors.StrainCounts(0.0), spec.strain_offset_counts);
  EXPECT_EQ(sensors.StrainCounts(0.1), spec.strain_offset_counts + std::round(0.1 * spec.strain_gain_counts_per_Nm));
  EXPECT_EQ(sensors.StrainCounts(100.0), spec.strain_max_counts);
  EXPECT_EQ(sensors.StrainCounts(-100.0), 0);
}

TEST(BarrettHandTest, MissingJointIsAClearError) {
  ModelPtr m = CompileMjcf("empty.xml", "<mujoco/>", {}, "empty");
  EXPECT_THAT([&] { BarrettHand hand(m.get(), HandParameters{}); },
              ThrowsMessage<SimulationError>(HasSubstr("hand model: missing 'f1_proximal'")));
}

TEST(BarrettHandTest, CompilerErrorsBecomeExceptions) {
  EXPECT_THAT(
      [&] { CompileMjcf("bad.xml", "<mujoco><worldbody><geom type=\"sphere\"/></worldbody>", {}, "scene bad"); },
      ThrowsMessage<SimulationError>(HasSubstr("scene bad: MuJoCo could not compile the model")));
}

}  // namespace
}  // namespace softbench::sim
