#pragma once
/// \file The simulator loop: one step() = hub round (every h: faults, congestion, planners, reservations, stall
/// detector) -> controllers -> dynamics -> executors -> safety monitor -> metrics. The parts live in their own
/// files (missions, faults, stall_detector, congestion, reservations, executive, safety_monitor) and all work on
/// one WorldState.
#include <array>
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
#include "src/sim/congestion.hpp"
#include "src/sim/reservations.hpp"
#include "src/sim/safety_monitor.hpp"
#include "src/sim/stall_group_replan.hpp"
#include "src/sim/stall_priority.hpp"
#include "src/sim/sim_model.hpp"
#include "src/sim/worker_pool.hpp"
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
  double avg_speed = 0.0;        ///< distance travelled while active / time active, summed over vehicles, cells/s
  long missions_completed = 0;   ///< missions done by all vehicles
  double throughput = 0.0;       ///< missions per simulated second
  long plans = 0;                ///< plans adopted or published (successful plan() calls and stall-priority pushes)
  long failed_plans = 0;         ///< plan() calls that found no path
  long planner_calls = 0;        ///< plan() calls of the planner (the denominator of plan_time_mean_us)
  double plan_time_mean_us = 0;  ///< mean CPU time (thread) of one plan() call, microseconds
  double plan_time_max_us = 0;   ///< longest plan() call (thread CPU time), microseconds
  SafetyCounts safety;           ///< invariant violations and contacts
  double min_margin_cells = 0.0;  ///< smallest safety margin so far (SafetyMonitor::min_margin), NaN unless monitor.margin
  long faults_injected = 0;      ///< failures, delayed grants and lost messages injected
  long stall_events = 0;         ///< stall events detected
  long stalls_open = 0;          ///< stall events not cleared at the end
  long stalls_open_standing = 0; ///< of those, the events whose vehicles are within one cell of where they last got closer
  double no_progress_max_s = 0;  ///< longest time a working vehicle went without getting closer to its target, s
  int no_progress_max_vehicle = -1;  ///< that vehicle (-1: none)
  double no_progress_max_at_s = 0;   ///< when that wait was read (its end, or the run's end if still waiting), s
  double mission_time_max_s = 0;  ///< longest time a working vehicle spent on one mission (finished or not), s
  int mission_time_max_vehicle = -1;  ///< that vehicle (-1: none)
  double mission_time_max_at_s = 0;   ///< when that time was read (the arrival, or the run's end if unfinished), s
};

/// Runs one scenario: owns the model (scenario, grid, options), the world state, the planner and the backend.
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
  /// Runs the per-vehicle work of each physics step (controllers, the ideal backend's step, the safety monitor's
  /// I2/I3 checks) on `threads` threads, split by vehicle ranges; hub rounds (planners, reservations) and everything
  /// else stay in order on the calling thread. Results are bit-identical for any thread count. 1 (the default):
  /// no worker threads.
  void set_threads(int threads);
  /// The thread count set by set_threads (1 by default).
  int threads() const { return pool_ ? pool_->parts() : 1; }

  /// The constant model.
  const Scenario& scenario() const { return sc_; }
  /// The model as the simulator's parts read it (scenario, grid, planner options, backend tolerances).
  const SimModel& model() const { return model_; }
  /// The grid.
  const Grid& grid() const { return grid_; }
  /// The hub (reservations, published trajectories), part of the world state.
  const Hub& hub() const { return w_.hub; }
  /// The mutable world state.
  const WorldState& world() const { return w_; }
  /// The dynamics backend.
  const Dynamics& dynamics() const { return *dyn_; }
  /// The planner.
  const Planner& planner() const { return *planner_; }
  /// The safety monitor (which vehicles broke I2/I3 at the last step; its min_margin()).
  const SafetyMonitor& monitor() const { return monitor_; }
  /// The joint re-plans of stall groups so far (planner.NAME.group_replan).
  const StallGroupReplan& group_replan() const { return group_replan_; }
  /// The motion goals of the last step (what the controllers asked for).
  const std::vector<MotionGoal>& goals() const { return goals_; }
  /// Figures so far.
  RunSummary summary() const;

 private:
  void hub_round();
  void step_passes();
  void plan(int v, double cost_scale, bool commit);
  void yield_to_priority();
  // Joint re-plans of stall groups (planner.NAME.group_replan), at the stall detector's rounds.
  void replan_groups();
  void sample_timeline();

  Scenario sc_;
  Grid grid_;
  PlannerOptions opt_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Dynamics> dyn_;
  std::unique_ptr<WorkerPool> pool_;  // per-vehicle work of a step on threads (nullptr: one thread)
  SimModel model_;
  WorldState w_;
  SafetyMonitor monitor_;
  CongestionField congestion_;
  Reservations reservations_;
  long round_steps_ = 1;                // physics steps per hub round
  bool strict_ = false;
  std::vector<MotionGoal> goals_;       // controllers' output of the last step
  std::vector<VehicleState> before_;    // scratch: states before the dynamics step (step_passes)
  /// Vehicles per block of the one-thread step (step()): a block's per-vehicle data (two runtime lines, states
  /// before and after, goal, the monitor's run and pose, about 400 bytes a vehicle) stays in a 32 KB L1 cache.
  static constexpr int kStepBlock = 32;
  std::array<VehicleState, kStepBlock> block_before_{};  // scratch: a block's states before the dynamics step
  std::vector<int> occupant_cells_;     // scratch: cell (dense) of each vehicle's centre this round
  std::vector<int> planning_;           // scratch: vehicles that plan in this hub round
  std::vector<std::uint8_t> wants_;     // scratch: wants_plan of each vehicle this hub round (1: wants to plan)
  StallPriority priority_;              // stall priority of this hub round
  StallGroupReplan group_replan_;       // joint re-plans of stall groups (planner.NAME.group_replan)
  std::vector<Yielder> yielders_;           // scratch: vehicles that must yield to a priority vehicle
  std::vector<Push> chain_;                 // scratch: the vehicles of one push and their trajectories
};

}  // namespace hw
