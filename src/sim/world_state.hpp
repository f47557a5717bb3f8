#pragma once
/// \file The mutable state of a run (as MuJoCo's mjData beside the constant model): clock, vehicles, the hub's
/// reservations and published trajectories, RNG streams, fault queue, safety counts, stalls and timeline. The
/// dynamics backend keeps its own internal state (e.g. Box2D bodies) and hashes it itself (Dynamics::hash_state).
#include <cstdint>
#include <limits>
#include <vector>

#include "src/core/faults_def.hpp"
#include "src/core/hub.hpp"
#include "src/core/rng.hpp"
#include "src/core/trajectory.hpp"
#include "src/core/vehicle_state.hpp"
#include "src/sim/safety_monitor.hpp"

namespace hw {

/// What a vehicle is doing with its trajectory.
enum class Mode : std::uint8_t {
  Idle,      ///< at rest, no trajectory to execute (planning next)
  Waiting,   ///< at rest, executing a planned Wait
  Rotating,  ///< turning in place
  Moving,    ///< driving a leg toward its break point w
};

/// Per-vehicle executive state: trajectory progress, reservation aim, mission and counters.
///
/// Layout: the fields the per-physics-step loops read and write for every vehicle (run_controllers,
/// advance_executors; the hub round's wants_plan and refresh_estimate) come first, in the struct's first two cache
/// lines, and the struct is cache-line aligned: a large fleet's loops then touch two lines per vehicle instead of
/// four or five (tests/sim/world_state_layout_test.cpp). The order of fields changes nothing else.
struct alignas(64) VehicleRuntime {
  // Cache line 0: what every step reads for every vehicle.
  Mode mode = Mode::Idle;       ///< current activity
  bool active = true;           ///< false while failed: no hub traffic, stops inside its reservation
  bool has_target = false;      ///< false when the explicit target list is exhausted
  // Copies of what the per-physics-step code reads of the leg, kept beside the fields above: leg and traj live on
  // the heap, one random cache miss each per vehicle and step on a large fleet. Set with the leg and with aim.
  Decision leg_d = Decision::Wait;  ///< Moving: decision of traj.steps[k] (the leg's direction)
  Orient leg_r = Orient::H;     ///< Moving: orientation of traj.steps[k]
  int aim = 0;                  ///< Moving: index into `leg` of the cell it brakes into (its reserved reach)
  Cell aim_cell;                ///< Moving: cell of leg[aim]
  Cell w_cell;                  ///< Moving: cell of leg.back(), the break point w
  double still_since = 0.0;     ///< time the vehicle last moved while in Moving, s
  double odometer = 0.0;        ///< distance travelled, cells
  double active_time = 0.0;     ///< time spent active, s
  double active_distance = 0.0; ///< distance travelled while active, cells
  // Cache line 1: the leg's bounds and the other modes' targets.
  std::vector<int> leg;         ///< Moving: cells (dense) of steps k..leg_end, in order
  std::size_t k = 0;            ///< index of the step the vehicle is at (or leaving)
  std::size_t leg_end = 0;      ///< Moving: index of the break point w in traj.steps
  double wait_until = 0.0;      ///< Waiting: end of the wait, s
  double rotate_to = 0.0;       ///< Rotating: target heading, rad
  double next_plan_at = 0.0;    ///< earliest time of the next planning attempt, s
  // The rest: read when a segment, a plan, a mission or a fault changes, or by the stall detector and priority.
  Trajectory traj;              ///< the trajectory being executed (also published on the hub)
  Cell target;                  ///< final destination f of the current mission
  std::size_t next_target = 0;  ///< index into the scenario's explicit target list
  int missions = 0;             ///< missions completed
  long plans = 0;               ///< successful plan() calls
  long failed_plans = 0;        ///< plan() calls that found no path
  double last_arrival = -1.0;   ///< time the last mission was completed, s (-1: none yet)
  double inactive_until = 0.0;  ///< while failed: time it comes back, s (infinity = never)
  long failures = 0;            ///< times this vehicle failed
  int cycle_start_missions = 0; ///< `inactive_every.at: random`: missions completed when its current cycle began
  double cycle_fail_at = std::numeric_limits<double>::infinity();  ///< ... and that cycle's failure moment, s
                                                                   ///< (infinity: none pending)
  int best_distance = 0;        ///< stall detector: shortest distance to go to the target so far (route length), cells
  double last_progress = 0.0;   ///< stall detector: last time it got closer to its target (or was inactive), s
  int stall_event = -1;         ///< stall detector: index of the open stall event it belongs to, or -1
  double mission_since = 0.0;   ///< when its current mission began (or it last came back to work on it), s
  int progress_cell = -1;       ///< stall detector: index of its cell when last_progress was set (-1: not yet)
  bool priority_planned = false; ///< stall priority: has planned with priority since it last got priority
  double yield_after = 0.0;     ///< stall priority: earliest time of its next re-plan to yield to a priority vehicle, s
  long push_plans = -1;         ///< stall priority: its plan count right after it adopted its last push (-1: none)
  /// `priority_release`: the last_progress its local clock belongs to (NaN: none), s
  double release_wait_of = std::numeric_limits<double>::quiet_NaN();
  int release_best = 0;         ///< `priority_release`: shortest distance to go on that clock, cells
  double release_since = 0.0;   ///< `priority_release`: when that distance was last shortened, s
  bool driving_back = false;    ///< `priority_release`: got closer within priority_release s: passed over for priority
  /// `group_replan`: when it last seeded a group, s (-infinity: never)
  double group_seeded_at = -std::numeric_limits<double>::infinity();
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

/// A reservation request the late hub (`faults.hub_delay_rounds`) has not answered yet.
struct PendingRequest {
  long due_round = 0;      ///< hub round in which the hub answers it
  int vehicle = -1;        ///< the requesting vehicle
  std::vector<int> cells;  ///< cells (dense) asked for, in order
};

/// What a rogue vehicle (`faults.rogue`) ignores, once it has turned rogue.
struct RogueState {
  RogueKind kind = RogueKind::None;  ///< None until its `at`
  double brake_fraction = 1.0;       ///< no_brakes: deceleration limit, fraction of u-bar
  Orient throttle_axis = Orient::H;  ///< stuck_throttle: axis it drives along (its heading's at `at`)
  int throttle_sign = 1;             ///< stuck_throttle: +1 toward +x/+y, -1 toward -x/-y
};

/// Everything that changes during a run.
struct WorldState {
  /// The state at time 0 before vehicles are placed: `vehicles` vehicles on `grid` (which must outlive it).
  WorldState(const Grid& grid, int vehicles)
      : states(vehicles), vehicles(vehicles), hub(grid, vehicles), pub_offset(vehicles, 0) {}

  double time = 0.0;                     ///< simulation time, s
  long step = 0;                         ///< physics steps taken
  long round = 0;                        ///< hub rounds held
  std::vector<VehicleState> states;      ///< continuous states (contiguous for the dynamics backend)
  std::vector<VehicleRuntime> vehicles;  ///< executive states
  Hub hub;                               ///< reservations, published trajectories, occupants, congestion levels
  std::vector<std::size_t> pub_offset;   ///< per vehicle: steps of its traj cut off in its published copy
  std::vector<PendingRequest> pending;   ///< requests the late hub has not answered yet, in arrival order
  Rng rng;                               ///< mission draws
  Rng fault_rng{0};                      ///< fault draws (separate stream)
  SafetyCounts safety;                   ///< invariant violations and contacts so far
  std::vector<StallEvent> stalls;        ///< stall events so far
  /// Longest time a working vehicle has gone without getting closer to its target (the stall detector's clock,
  /// read once a second), over the run so far, s: a few tens of seconds on a busy floor, hundreds for a lock.
  double no_progress_max_s = 0.0;
  int no_progress_max_vehicle = -1;      ///< the vehicle of no_progress_max_s (-1: none yet)
  double no_progress_max_at_s = 0.0;     ///< when no_progress_max_s was read, s
  /// Longest time a working vehicle has spent on one mission, over the run so far (a mission still running counts
  /// up to the stall detector's last reading; a failure restarts the clock on the vehicle's return), s: unlike
  /// no_progress_max_s it keeps running while a vehicle is sent round and round, so it shows starvation.
  double mission_time_max_s = 0.0;
  int mission_time_max_vehicle = -1;     ///< the vehicle of mission_time_max_s (-1: none yet)
  double mission_time_max_at_s = 0.0;    ///< when mission_time_max_s was read (the arrival, or a reading), s
  std::vector<TimelinePoint> timeline;   ///< samples every monitor.timeline_period
  long faults_injected = 0;              ///< failures + delayed grants + lost messages + rogue vehicles injected
  std::vector<RogueState> rogue;         ///< per vehicle when `faults.rogue` is configured, else empty
  double plan_time_total_us = 0.0;       ///< CPU time (this thread) of all plan() calls, microseconds (measured, not hashed)
  long planner_calls = 0;                ///< plan() calls (a stall-priority push calls none), counted with plan_time_total_us (not hashed)
  double plan_time_max_us = 0.0;         ///< longest plan() call, microseconds (measured, not hashed)
};

}  // namespace hw
