#pragma once
/// \file Ideal backend: the constrained double integrator integrated exactly, bang-bang phase by phase.
#include <vector>

#include "src/core/dynamics.hpp"

namespace hw {

/// Analytic dynamics: each degree of freedom follows the time-optimal profile exactly.
class IdealDynamics final : public Dynamics {
 public:
  /// A backend for the world described by `def`.
  explicit IdealDynamics(const DynamicsDef& def);
  /// "ideal".
  std::string_view name() const override { return "ideal"; }
  /// Nothing to create: the states are the model.
  void reset(std::span<const VehicleState> initial) override;
  /// Advances every vehicle exactly by dt.
  void step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) override;
  /// True: each vehicle's exact profile depends on its own goal and state only.
  bool steps_vehicles_independently() const override { return true; }
  /// Advances vehicles [begin, end) only.
  void step_vehicles(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states, std::size_t begin,
                     std::size_t end) override;

 private:
  DynamicsDef def_;
};

/// Advances one vehicle's state exactly by dt toward its goal (shared by tests and the track tool).
void ideal_advance(const Grid& grid, const Limits& lim, const MotionGoal& goal, double dt, VehicleState& s);

/// The step of a vehicle at rest on its goal, done without ideal_advance (about a fifth of all vehicle-steps of a
/// table-2 run: held short of a reservation, or waiting). If `s` is at rest on the goal (Hold; Translate with
/// s.v == 0 and the coordinate along the axis on the target's; Rotate with s.omega == 0 and the heading on the
/// target's; not in unit-time mode), writes exactly what ideal_advance(grid, lim, goal, dt, s) would (it snaps that
/// coordinate onto the target's and sets v and omega to +0) and returns true; otherwise leaves `s` alone and
/// returns false. Bit for bit the same (tests/physics/ideal_dynamics_test.cpp compares the two on random states).
inline bool ideal_rest_step(const Limits& lim, const MotionGoal& goal, VehicleState& s) {
  if (goal.kind == MotionGoal::Kind::Translate) {  // most vehicle-steps: tested first, and most leave at s.v
    if (s.v != 0.0 || lim.unit_time) return false;
    const bool along_x = goal.axis == Orient::H;
    const double tgt = along_x ? goal.x : goal.y;
    double& pos = along_x ? s.x : s.y;
    // tgt - pos == 0 exactly when both are finite and equal: then ideal_advance's e is +-0, bang_bang_advance
    // returns 0 at rest and ideal_advance snaps pos onto tgt (a -0 pos becomes tgt's +0).
    if (tgt - pos != 0.0) return false;
    pos = tgt;
  } else if (goal.kind == MotionGoal::Kind::Rotate) {
    if (s.omega != 0.0 || lim.unit_time || goal.theta - s.theta != 0.0) return false;
    s.theta = goal.theta;
  } else if (goal.kind != MotionGoal::Kind::Hold) {
    return false;
  }
  s.v = 0.0;
  s.omega = 0.0;
  return true;
}

}  // namespace hw
