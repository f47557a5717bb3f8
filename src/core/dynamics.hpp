#pragma once
/// \file Interface of the dynamics backends (ideal analytic integrator, Box2D rigid bodies).
#include <cstdint>
#include <span>
#include <string_view>

#include "src/core/grid.hpp"
#include "src/core/limits.hpp"
#include "src/core/state_hasher.hpp"
#include "src/core/vehicle_state.hpp"

namespace hw {

/// Advances every vehicle's continuous state by one physics step toward its motion goal.
class Dynamics {
 public:
  virtual ~Dynamics() = default;
  /// Backend name ("ideal", "box2d").
  virtual std::string_view name() const = 0;
  /// Creates the vehicles at their initial states (called once before the first step).
  virtual void reset(std::span<const VehicleState> initial) = 0;
  /// Advances by dt seconds: reads goals, writes the new states (poses read back from the backend).
  virtual void step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) = 0;
  /// True if step() advances each vehicle on its own (no shared state), so that step_vehicles() over disjoint
  /// ranges, run concurrently, gives exactly what step() gives (the ideal backend; not Box2D's one world).
  virtual bool steps_vehicles_independently() const { return false; }
  /// Advances vehicles [begin, end) only; meaningful only when steps_vehicles_independently() (else: step()).
  virtual void step_vehicles(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states,
                             std::size_t begin, std::size_t end) {
    (void)begin;
    (void)end;
    step(goals, dt, states);
  }
  /// Cumulative count of vehicle-vehicle contacts that began (0 for backends without contacts).
  virtual long vehicle_contacts() const { return 0; }
  /// Cumulative count of vehicle-obstacle (shelf, wall) contacts that began (0 for backends without contacts).
  virtual long obstacle_contacts() const { return 0; }
  /// Position tolerance for "arrived at the target", cells.
  virtual double arrive_tol() const { return 1e-9; }
  /// Speed tolerance for "at rest", cells/s (and rad/s for rotation).
  virtual double rest_tol() const { return 1e-9; }
  /// Wall time spent inside the physics engine's own step (Box2D: b2World::Step) so far, s (0: not measured).
  virtual double engine_time_s() const { return 0.0; }
  /// Adds the backend's own mutable state (beyond the VehicleState it writes back) to `h`; the ideal backend has
  /// none, Box2D adds every body's pose and velocities, the tracking references and the contact bookkeeping.
  virtual void hash_state(StateHasher& h) const { (void)h; }
};

/// Everything a backend needs to know about the world it simulates.
struct DynamicsDef {
  Grid grid;                   ///< the grid (wrap, size, obstacles)
  Limits limits;               ///< dynamic limits
  Footprint footprint;         ///< vehicle rectangle
  double dt = 0.01;            ///< physics step, s
  std::uint64_t seed = 1;      ///< scenario seed (Box2D: its `spread:` draws and sensor-noise streams derive from it)
};

}  // namespace hw
