#pragma once
/// \file Interface of the grid planners: plan(request, hub view) -> discrete trajectory.
#include <span>
#include <string_view>

#include "src/core/hub.hpp"
#include "src/core/limits.hpp"
#include "src/core/trajectory.hpp"
#include "src/core/vehicle_state.hpp"

namespace hw {

/// What a vehicle asks its planner for.
struct PlanRequest {
  int vehicle = -1;            ///< the planning vehicle
  DiscreteState start;         ///< its discrete state now (at rest)
  Cell goal;                   ///< final destination f (target cell)
  double now = 0.0;            ///< simulation time, s: t_0 of the trajectory
  VehicleState state;          ///< its continuous state at planning time
  Limits limits;               ///< dynamic limits (for the timing model)
  double cost_scale = 1.0;     ///< iterative planning: factor on conflict costs in this round, 0..1
  /// Stall priority: vehicles whose published trajectories this plan must keep clear of (hard constraints, highest
  /// priority first; empty: none). Planners that do not know it (all but aha and whca) ignore it.
  std::span<const int> yield_to;
  /// Stall priority: this vehicle has priority; the vehicles not in `yield_to` are ignored (they yield to it).
  bool priority = false;
};

/// A planner's answer.
struct PlanResult {
  Trajectory trajectory;  ///< the plan (valid when found)
  bool found = false;     ///< false when no path was found within the search bound
  long expanded = 0;      ///< nodes expanded by the search
};

/// Default of PlannerOptions::priority_max (the stall priority's cap before it became a parameter).
inline constexpr int kDefaultPriorityMax = 4;

/// Options every planner shares, applied by the simulator around plan() calls.
struct PlannerOptions {
  double replan_after = 3.0;       ///< t-hat: re-plan after this long without moving, s
  bool congestion = false;         ///< congestion avoidance on/off
  double congestion_tau = 5.0;     ///< tau: time constant of the congestion level, s
  double congestion_c_max = 2.0;   ///< c_max: congestion level of a cell with a stopped vehicle, s
  int iterative_rounds = 1;        ///< planning rounds for vehicles planning in the same hub round (1 = off)
  double iterative_step = 0.0;     ///< factor added to conflict costs each round (0: 1/(rounds-1)); last round 1
  double priority_after = 0.0;     ///< stall priority: a vehicle without progress this long gets priority, s (0: off)
  int priority_max = kDefaultPriorityMax;  ///< stall priority: at most this many vehicles hold priority at once
  /// Stall priority: a vehicle that has got closer to its target within this long (though not closer than its best)
  /// neither gets nor keeps priority: it is driving freely, s (0: off).
  double priority_release = 0.0;
  /// Stall priority: a vehicle on its current mission this long also gets priority (until it arrives), s (0: off).
  double priority_mission_after = 0.0;
  bool group_replan = false;       ///< joint windowed re-plan of the vehicles around a long-stuck vehicle on/off
};

/// A grid planner. The hub is read-only: planners never reserve.
class Planner {
 public:
  virtual ~Planner() = default;
  /// Planner name as used in scenarios.
  virtual std::string_view name() const = 0;
  /// Plans a trajectory from request.start to request.goal using what the hub knows.
  virtual PlanResult plan(const PlanRequest& request, const Hub& hub) = 0;
};

}  // namespace hw
