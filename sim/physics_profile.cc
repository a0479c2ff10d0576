#include "sim/physics_profile.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace softbench::sim {
namespace {

mjtNum SecondsSinceStart() {
  static const auto start = std::chrono::steady_clock::now();
  return std::chrono::duration<mjtNum>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PhysicsProfile& PhysicsProfile::operator+=(const PhysicsProfile& p) {
  steps += p.steps;
  step_s += p.step_s;
  forward_s += p.forward_s;
  frame_forward_s += p.frame_forward_s;
  collision_s += p.collision_s;
  make_constraints_s += p.make_constraints_s;
  project_s += p.project_s;
  solver_s += p.solver_s;
  kinematics_s += p.kinematics_s;
  inertia_s += p.inertia_s;
  velocity_s += p.velocity_s;
  actuation_s += p.actuation_s;
  acceleration_s += p.acceleration_s;
  solver_iterations += p.solver_iterations;
  contacts += p.contacts;
  constraints += p.constraints;
  peak_contacts = std::max(peak_contacts, p.peak_contacts);
  peak_constraints = std::max(peak_constraints, p.peak_constraints);
  peak_stack = std::max(peak_stack, p.peak_stack);
  return *this;
}

void EnableMujocoTimers() { mjcb_time = SecondsSinceStart; }

void ResetPhysicsTimers(mjData* d) { std::memset(d->timer, 0, sizeof(d->timer)); }

void CountStep(const mjData* d, PhysicsProfile* profile) {
  ++profile->steps;
  profile->solver_iterations += d->solver_iter;
  profile->contacts += d->ncon;
  profile->constraints += d->nefc;
}

PhysicsProfile ReadPhysicsProfile(const mjData* d, const PhysicsProfile& counted) {
  PhysicsProfile p = counted;
  const auto total = [d](int timer) { return static_cast<double>(d->timer[timer].duration); };
  p.step_s = total(mjTIMER_STEP);
  p.forward_s = total(mjTIMER_FORWARD);
  p.kinematics_s = total(mjTIMER_POS_KINEMATICS);
  p.inertia_s = total(mjTIMER_POS_INERTIA);
  p.collision_s = total(mjTIMER_POS_COLLISION);
  p.make_constraints_s = total(mjTIMER_POS_MAKE);
  p.project_s = total(mjTIMER_POS_PROJECT);
  p.velocity_s = total(mjTIMER_VELOCITY);
  p.actuation_s = total(mjTIMER_ACTUATION);
  p.acceleration_s = total(mjTIMER_ACCELERATION);
  p.solver_s = total(mjTIMER_CONSTRAINT);
  p.peak_contacts = d->maxuse_con;
  p.peak_constraints = d->maxuse_efc;
  p.peak_stack = d->maxuse_stack;
  return p;
}

}  // namespace softbench::sim
