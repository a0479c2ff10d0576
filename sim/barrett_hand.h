#pragma once
// The Barrett BH8's drive train on top of the MuJoCo model in models/barrett_bh8.xml: one motor per
// finger drives the proximal link (125:1) and, through the gears, the distal link (93.75:1 absolute,
// so 375:1 relative to the proximal link); the TorqueSwitch clutch releases the proximal link once it
// is blocked above its breakaway torque, after which the motor drives the distal link alone. One
// spread motor (17.5:1) turns F1 and F2 symmetrically. Encoders count motor-shaft angle.
#include <mujoco/mujoco.h>

#include <array>

namespace softbench::sim {

// Gear ratios and limits of the hand (Barrett BH8-280/282 documentation; models/README.md).
struct HandParameters {
  double proximal_ratio = 125.0;        // motor rad per proximal-link rad
  double distal_absolute_ratio = 93.75; // motor rad per distal-link rad (absolute) while coupled
  double spread_ratio = 17.5;           // spread motor rad per spread-joint rad
  double breakaway_torque_Nm = 0.5;     // proximal torque at which the TorqueSwitch releases
  double motor_speed_rad_s = 250.0;     // finger motor slew rate (≈ 2 rad/s at the proximal joint)
  double spread_speed_rad_s = 20.0;     // spread motor slew rate

  // Distal rad per motor rad relative to the proximal link while coupled: 1/93.75 - 1/125 = 1/375.
  double DistalRelativeRatio() const {
    return 1.0 / (1.0 / distal_absolute_ratio - 1.0 / proximal_ratio);
  }
  void Validate() const;
};

// What one finger's drive train is doing.
struct FingerDriveState {
  double commanded_motor_rad = 0;  // motor setpoint after slew limiting
  double target_motor_rad = 0;     // where the script wants the motor
  bool broken_away = false;        // TorqueSwitch released: proximal held, distal driven alone
  double breakaway_motor_rad = 0;  // setpoint at the moment of breakaway
  double breakaway_proximal_rad = 0;  // proximal angle held after breakaway (by the worm gear)
  double breakaway_distal_rad = 0;    // distal angle at breakaway
};

class BarrettHand {
 public:
  // Looks up the hand's joints and actuators by name in `model`; throws SimulationError if absent.
  BarrettHand(const mjModel* model, const HandParameters& params);

  // Puts the spread joints (both F1 and F2) at `spread_motor_rad` at once, so that a scene starts
  // with the fingers already spread instead of sweeping through the object. Call before stepping.
  void ResetSpread(const mjModel* model, mjData* data, double spread_motor_rad);

  // Motor targets in motor radians (finger i = 0..2 is F1..F3); reached at the motor slew rate.
  void SetTargets(const std::array<double, 3>& finger_motor_rad, double spread_motor_rad);

  // Advances the drive train by one physics step and writes the actuator targets into data->ctrl;
  // switches the worm-gear locks (equality constraints of `model`) at breakaway and re-engagement.
  // Call before mj_step.
  void ApplyControl(mjModel* model, mjData* data);

  // Motor-shaft angle of each finger as its encoder sees it, from the actual joint angles.
  std::array<double, 3> FingerMotorAngles(const mjData* data) const;
  double SpreadMotorAngle(const mjData* data) const;

  double ProximalAngle(const mjData* data, int finger) const;
  double DistalAngle(const mjData* data, int finger) const;  // relative to the proximal link
  double SpreadAngle(const mjData* data) const;
  const FingerDriveState& drive(int finger) const { return drive_[finger]; }
  const HandParameters& params() const { return params_; }

  // Geom and joint ids, for sensing.
  int distal_geom(int finger) const { return distal_geom_[finger]; }
  int proximal_geom(int finger) const { return proximal_geom_[finger]; }
  int distal_joint(int finger) const { return distal_joint_[finger]; }
  int distal_body(int finger) const { return distal_body_[finger]; }

 private:
  HandParameters params_;
  std::array<FingerDriveState, 3> drive_{};
  double spread_commanded_ = 0;
  double spread_target_ = 0;
  std::array<int, 3> proximal_qpos_{}, proximal_dof_{}, distal_qpos_{};
  std::array<int, 3> proximal_actuator_{}, distal_actuator_{};
  std::array<int, 3> distal_geom_{}, proximal_geom_{}, distal_joint_{}, distal_body_{};
  std::array<int, 3> worm_gear_{};  // equality ids of the proximal locks
  int spread_qpos_ = 0;
  int spread2_qpos_ = 0;
  int spread_actuator_ = 0;
};

}  // namespace softbench::sim
