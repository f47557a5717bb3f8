#pragma once
/// \file The simulator loop: one step() = hub round (every h) -> planners -> reservations -> controllers
/// -> dynamics -> executors -> safety monitor -> metrics.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/core/dynamics.hpp"
#include "src/core/grid.hpp"
#include "src/core/hub.hpp"
#include "src/core/planner.hpp"
#include "src/core/scenario.hpp"
#include "src/sim/safety_monitor.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// Thrown in strict mode at the first invariant violation.
class SafetyAbort : public std::runtime_error {
 public:
  /// An abort with the monitor's description of the violation.
  explicit SafetyAbort(const std::string& what) : std::runtime_error(what) {}
};

/// Figures of a run so far.
struct RunSummary {
  double sim_time_s = 0.0;       ///< simulated time, s
  double avg_speed = 0.0;        ///< mean over vehicles of distance / time, cells/s
  long missions_completed = 0;   ///< missions done by all vehicles
  double throughput = 0.0;       ///< missions per simulated second
  long plans = 0;                ///< successful plan() calls
  long failed_plans = 0;         ///< plan() calls that found no path
  double plan_time_mean_us = 0;  ///< mean wall time of one plan() call, microseconds
  double plan_time_max_us = 0;   ///< longest plan() call, microseconds
  SafetyCounts safety;           ///< invariant violations and contacts
  long faults_injected = 0;      ///< failures, delayed grants and lost messages injected
  long stall_events = 0;         ///< stall events detected
  long stalls_open = 0;          ///< stall events not cleared at the end
};

/// Runs one scenario: owns the grid, the hub, the world state, the planner and the dynamics backend.
class Simulator {
 public:
  /// A simulator for `scenario` (copied) using the given planner, shared options and backend.
  Simulator(const Scenario& scenario, std::unique_ptr<Planner> planner, PlannerOptions options,
            std::unique_ptr<Dynamics> dynamics);

  /// Advances by one physics step.
  void step();
  /// Steps until the simulated time reaches `t` (s); `progress` (may be empty) is called about every 1000 steps.
  void run_until(double t, const std::function<void(const Simulator&)>& progress = {});
  /// In strict mode step() throws SafetyAbort at the first invariant violation.
  void set_strict(bool strict) { strict_ = strict; }

  /// The constant model.
  const Scenario& scenario() const { return sc_; }
  /// The grid.
  const Grid& grid() const { return grid_; }
  /// The hub (reservations, published trajectories).
  const Hub& hub() const { return hub_; }
  /// The mutable world state.
  const WorldState& world() const { return w_; }
  /// The dynamics backend.
  const Dynamics& dynamics() const { return *dyn_; }
  /// The planner.
  const Planner& planner() const { return *planner_; }
  /// The motion goals of the last step (what the controllers asked for).
  const std::vector<MotionGoal>& goals() const { return goals_; }
  /// Figures so far.
  RunSummary summary() const;

 private:
  void hub_round();
  void plan_vehicle(int v, double cost_scale, bool commit);
  void update_congestion();
  void refresh_estimate(int v);
  void reserve_vehicle(int v);
  void start_segment(int v);
  void finish_trajectory(int v);
  void draw_target(int v);
  void controllers();
  void advance_executors(const std::vector<VehicleState>& before);
  bool wants_plan(int v) const;
  void update_faults();
  void fail_vehicle(int v, double duration);
  void process_due_requests();
  void update_stalls();
  void note_progress(int v);
  double along_to_w(int v) const;

  Scenario sc_;
  Grid grid_;
  Hub hub_;
  WorldState w_;
  std::unique_ptr<Planner> planner_;
  PlannerOptions opt_;
  std::unique_ptr<Dynamics> dyn_;
  SafetyMonitor monitor_;
  SafetyCounts safety_;
  std::vector<MotionGoal> goals_;
  std::vector<VehicleState> before_;
  std::vector<int> scratch_cells_;
  std::vector<int> keep_;
  std::vector<int> occupant_cells_;
  std::vector<int> planning_;  // vehicles that plan in the current hub round
  std::vector<std::uint8_t> stopped_in_;  // per cell: a stopped vehicle is in it (congestion input)
  std::vector<std::size_t> pub_offset_;  // per vehicle: steps of traj cut off in its published copy
  struct PendingRequest {
    long due_round;
    int vehicle;
    std::vector<int> cells;
  };
  std::vector<PendingRequest> pending_;  // requests the late hub has not answered yet
  long round_ = 0;
  long round_steps_ = 10;
  bool strict_ = false;
  double plan_time_total_us_ = 0.0;
  double plan_time_max_us_ = 0.0;
};

}  // namespace hw
