#pragma once
// Where a scene's physics time goes: MuJoCo's own per-stage timers (mjData.timer) summed over the
// steps a simulator took, with the solver's iterations and the contact and constraint counts, so that
// each scene's cost can be explained stage by stage (bench/sim_bench, docs/results/speed.md).
#include <mujoco/mujoco.h>

namespace softbench::sim {

// Totals over `steps` physics steps (and the forward passes between them), seconds.
struct PhysicsProfile {
  long steps = 0;
  double step_s = 0;              // mj_step as a whole
  double forward_s = 0;           // mj_forward: inside mj_step and the per-frame passes
  double frame_forward_s = 0;     // the per-frame passes alone (exact state at each camera frame)
  double kinematics_s = 0;        // positions: kinematics, centre of mass, tendons, transmission
  double inertia_s = 0;           // positions: composite inertia and its factorisation
  double collision_s = 0;         // positions: broad and narrow phase
  double make_constraints_s = 0;  // positions: constraint Jacobians
  double project_s = 0;           // positions: constraint projection (the solver's matrices)
  double velocity_s = 0;
  double actuation_s = 0;
  double acceleration_s = 0;
  double solver_s = 0;            // the constraint solver
  long solver_iterations = 0;     // summed over the steps
  long contacts = 0;              // summed over the steps
  long constraints = 0;           // summed over the steps
  // The most ever in use since the model's data was made (settling included): what the njmax,
  // nconmax and nstack budgets of sim/mjcf_builder.cc must cover.
  int peak_contacts = 0;
  int peak_constraints = 0;
  long peak_stack = 0;  // mjtNum slots

  // Sums another run's profile into this one (several runs of one benchmark).
  PhysicsProfile& operator+=(const PhysicsProfile& other);

  // What mj_step spends outside its mj_forward: the integrator and the checks.
  double integration_s() const { return step_s - (forward_s - frame_forward_s); }
};

// Sets MuJoCo's timer callback (process-wide), without which mjData.timer stays zero.
void EnableMujocoTimers();

// Starts a fresh count: clears d's timers.
void ResetPhysicsTimers(mjData* d);

// After a step: adds its solver iterations, contacts and constraints to `profile`.
void CountStep(const mjData* d, PhysicsProfile* profile);

// The timers since the last reset, with the step counts `counted` gathered by CountStep.
PhysicsProfile ReadPhysicsProfile(const mjData* d, const PhysicsProfile& counted);

}  // namespace softbench::sim
