#include "sim/barrett_hand.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "sim/mujoco_errors.h"

namespace softbench::sim {

void HandParameters::Validate() const {
  if (!(proximal_ratio > 0 && distal_absolute_ratio > 0 && distal_absolute_ratio < proximal_ratio)) {
    throw InputError("hand: gear ratios must satisfy 0 < distal_absolute_ratio < proximal_ratio");
  }
  if (!(spread_ratio > 0 && breakaway_torque_Nm > 0 && motor_speed_rad_s > 0 && spread_speed_rad_s > 0)) {
    throw InputError("hand: spread ratio, breakaway torque and motor speeds must be > 0");
  }
}

namespace {

int Id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw SimulationError("hand model: missing '" + name + "'");
  return id;
}

constexpr double kStalledSpeed_rad_s = 0.05;

double Slew(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

BarrettHand::BarrettHand(const mjModel* m, const HandParameters& params) : params_(params) {
  params_.Validate();
  for (int i = 0; i < 3; ++i) {
    const std::string f = "f" + std::to_string(i + 1);
    const int proximal_joint = Id(m, mjOBJ_JOINT, f + "_proximal");
    proximal_qpos_[i] = m->jnt_qposadr[proximal_joint];
    proximal_dof_[i] = m->jnt_dofadr[proximal_joint];
    distal_joint_[i] = Id(m, mjOBJ_JOINT, f + "_distal");
    distal_qpos_[i] = m->jnt_qposadr[distal_joint_[i]];
    proximal_actuator_[i] = Id(m, mjOBJ_ACTUATOR, f + "_proximal");
    distal_actuator_[i] = Id(m, mjOBJ_ACTUATOR, f + "_distal");
    distal_geom_[i] = Id(m, mjOBJ_GEOM, f + "_distal");
    proximal_geom_[i] = Id(m, mjOBJ_GEOM, f + "_proximal");
    distal_body_[i] = Id(m, mjOBJ_BODY, f + "_distal");
    worm_gear_[i] = Id(m, mjOBJ_EQUALITY, f + "_worm_gear");
  }
  spread_qpos_ = m->jnt_qposadr[Id(m, mjOBJ_JOINT, "f1_spread")];
  spread2_qpos_ = m->jnt_qposadr[Id(m, mjOBJ_JOINT, "f2_spread")];
  spread_actuator_ = Id(m, mjOBJ_ACTUATOR, "spread");
}

void BarrettHand::ResetSpread(const mjModel* m, mjData* d, double spread_motor_rad) {
  spread_target_ = spread_commanded_ = std::max(0.0, spread_motor_rad);
  const double q = spread_commanded_ / params_.spread_ratio;
  d->qpos[spread_qpos_] = q;
  d->qpos[spread2_qpos_] = q;  // the coupling equality keeps F2 equal to F1
  d->ctrl[spread_actuator_] = q;
  mj_forward(m, d);
}

void BarrettHand::SetTargets(const std::array<double, 3>& finger_motor_rad, double spread_motor_rad) {
  for (int i = 0; i < 3; ++i) drive_[i].target_motor_rad = std::max(0.0, finger_motor_rad[i]);
  spread_target_ = std::max(0.0, spread_motor_rad);
}

void BarrettHand::ApplyControl(mjModel* m, mjData* d) {
  const double dt = m->opt.timestep;
  const double distal_relative_ratio = params_.DistalRelativeRatio();
  for (int i = 0; i < 3; ++i) {
    FingerDriveState& s = drive_[i];
    const double previous = s.commanded_motor_rad;
    s.commanded_motor_rad = Slew(previous, s.target_motor_rad, params_.motor_speed_rad_s * dt);
    const bool closing = s.commanded_motor_rad > previous;

    // TorqueSwitch: a blocked proximal link (servo torque above breakaway while closing) releases
    // the clutch; the proximal link then holds (its worm gear is not back-drivable).
    // "Blocked" means stalled: the position servo's transient torque while the link accelerates
    // freely is not a load and must not release the clutch.
    const bool stalled = std::fabs(d->qvel[proximal_dof_[i]]) < kStalledSpeed_rad_s;
    if (!s.broken_away && closing && stalled &&
        d->actuator_force[proximal_actuator_[i]] >= params_.breakaway_torque_Nm) {
      s.broken_away = true;
      // The motor is where its link is (the servo's setpoint may lead a stalled link); from here
      // on, all further motor travel goes to the distal link.
      s.breakaway_motor_rad = d->qpos[proximal_qpos_[i]] * params_.proximal_ratio;
      s.breakaway_proximal_rad = d->qpos[proximal_qpos_[i]];
      s.breakaway_distal_rad = d->qpos[distal_qpos_[i]];
      // The worm gear holds the link where it stalled, whatever the distal link's reaction: a
      // position servo alone let the object push it back by 0.02-0.03 rad on the sponges.
      m->eq_data[worm_gear_[i] * mjNEQDATA] = s.breakaway_proximal_rad;
      m->eq_active[worm_gear_[i]] = 1;
    }
    // Opening back past the breakaway point re-engages the clutch (the real hand re-arms it when
    // the finger opens against its stop; here it happens on the way back, which is equivalent for
    // repeated squeezes).
    if (s.broken_away && s.commanded_motor_rad <= s.breakaway_motor_rad) {
      s.broken_away = false;
      m->eq_active[worm_gear_[i]] = 0;
    }

    double proximal_target, distal_target;
    if (s.broken_away) {
      proximal_target = s.breakaway_proximal_rad;
      distal_target = s.breakaway_distal_rad +
                      (s.commanded_motor_rad - s.breakaway_motor_rad) / params_.distal_absolute_ratio;
    } else {
      proximal_target = s.commanded_motor_rad / params_.proximal_ratio;
      distal_target = s.commanded_motor_rad / distal_relative_ratio;
    }
    d->ctrl[proximal_actuator_[i]] = proximal_target;
    d->ctrl[distal_actuator_[i]] = distal_target;
  }
  spread_commanded_ = Slew(spread_commanded_, spread_target_, params_.spread_speed_rad_s * dt);
  d->ctrl[spread_actuator_] = spread_commanded_ / params_.spread_ratio;
}

std::array<double, 3> BarrettHand::FingerMotorAngles(const mjData* d) const {
  std::array<double, 3> motor{};
  for (int i = 0; i < 3; ++i) {
    const FingerDriveState& s = drive_[i];
    const double q_prox = d->qpos[proximal_qpos_[i]];
    const double q_dist = d->qpos[distal_qpos_[i]];
    // Coupled: the motor angle follows the proximal link. Broken away: the proximal link is still,
    // and the motor's further travel shows in the distal link at the distal gear ratio.
    motor[i] = s.broken_away
                   ? s.breakaway_proximal_rad * params_.proximal_ratio +
                         (q_dist - s.breakaway_distal_rad) * params_.distal_absolute_ratio
                   : q_prox * params_.proximal_ratio;
  }
  return motor;
}

double BarrettHand::SpreadMotorAngle(const mjData* d) const {
  return SpreadAngle(d) * params_.spread_ratio;
}

double BarrettHand::ProximalAngle(const mjData* d, int finger) const {
  return d->qpos[proximal_qpos_[finger]];
}
double BarrettHand::DistalAngle(const mjData* d, int finger) const {
  return d->qpos[distal_qpos_[finger]];
}
double BarrettHand::SpreadAngle(const mjData* d) const { return d->qpos[spread_qpos_]; }

}  // namespace softbench::sim
