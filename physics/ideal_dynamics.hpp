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

}  // namespace hw
