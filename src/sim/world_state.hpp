#pragma once
/// \file The mutable state of a run (as MuJoCo's mjData beside the constant model): vehicles, hub, clock.
#include <cstdint>
#include <vector>

#include "src/core/hub.hpp"
#include "src/core/rng.hpp"
#include "src/core/trajectory.hpp"
#include "src/core/vehicle_state.hpp"

namespace hw {

/// What a vehicle is doing with its trajectory.
enum class Mode : std::uint8_t {
  Idle,      ///< at rest, no trajectory to execute (planning next)
  Waiting,   ///< at rest, executing a planned Wait
  Rotating,  ///< turning in place
  Moving,    ///< driving a leg toward its break point w
};

/// Per-vehicle executive state: trajectory progress, reservation aim, mission and counters.
struct VehicleRuntime {
  Trajectory traj;              ///< the trajectory being executed (also published on the hub)
  std::size_t k = 0;            ///< index of the step the vehicle is at (or leaving)
  std::size_t leg_end = 0;      ///< Moving: index of the break point w in traj.steps
  Mode mode = Mode::Idle;       ///< current activity
  std::vector<int> leg;         ///< Moving: cells (dense) of steps k..leg_end, in order
  int aim = 0;                  ///< Moving: index into `leg` of the cell it brakes into (its reserved reach)
  double wait_until = 0.0;      ///< Waiting: end of the wait, s
  double rotate_to = 0.0;       ///< Rotating: target heading, rad
  Cell target;                  ///< final destination f of the current mission
  bool has_target = false;      ///< false when the explicit target list is exhausted
  std::size_t next_target = 0;  ///< index into the scenario's explicit target list
  double next_plan_at = 0.0;    ///< earliest time of the next planning attempt, s
  double still_since = 0.0;     ///< time the vehicle last moved while in Moving, s
  double odometer = 0.0;        ///< distance travelled, cells
  int missions = 0;             ///< missions completed
  long plans = 0;               ///< successful plan() calls
  long failed_plans = 0;        ///< plan() calls that found no path
  double last_arrival = -1.0;   ///< time the last mission was completed, s (-1: none yet)
  bool active = true;           ///< false while failed: no hub traffic, stops inside its reservation
  double inactive_until = 0.0;  ///< while failed: time it comes back, s (infinity = never)
  long failures = 0;            ///< times this vehicle failed
  double active_time = 0.0;     ///< time spent active, s
  double active_distance = 0.0; ///< distance travelled while active, cells
  int best_distance = 0;        ///< stall detector: closest Manhattan distance to the target so far, cells
  double last_progress = 0.0;   ///< stall detector: last time it got closer to its target (or was inactive), s
  int stall_event = -1;         ///< stall detector: index of the open stall event it belongs to, or -1
};

/// A group of vehicles that made no progress for `monitor.stall_after` seconds.
struct StallEvent {
  double detected_s = 0.0;       ///< when the group was first seen stalled, s
  double cleared_s = -1.0;       ///< when the last of them made progress again, s (-1: still stalled)
  std::vector<int> vehicles;     ///< every vehicle that was part of the group
  std::vector<Cell> cells;       ///< their cells when they joined
  int open = 0;                  ///< members still stalled
};

/// One sample of the run's timeline (every `monitor.timeline_period` seconds).
struct TimelinePoint {
  double t = 0.0;           ///< sample time, s
  long missions = 0;        ///< missions completed so far by the fleet
  double distance = 0.0;    ///< distance travelled so far by working vehicles, cells
  int active = 0;           ///< vehicles active (not failed) at the sample
  long violations = 0;      ///< safety violations and contacts so far
};

/// Everything that changes during a run.
struct WorldState {
  double time = 0.0;                     ///< simulation time, s
  long step = 0;                         ///< physics steps taken
  std::vector<VehicleState> states;      ///< continuous states (contiguous for the dynamics backend)
  std::vector<VehicleRuntime> vehicles;  ///< executive states
  Rng rng;                               ///< mission draws
  Rng fault_rng{0};                      ///< fault draws (separate stream)
  std::vector<StallEvent> stalls;        ///< stall events so far
  std::vector<TimelinePoint> timeline;   ///< samples every monitor.timeline_period
  long faults_injected = 0;              ///< failures + delayed grants + lost messages injected
};

}  // namespace hw
