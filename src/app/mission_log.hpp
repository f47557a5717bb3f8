#pragma once
/// \file Mission log (`run --missions FILE`): one CSV row per completed mission with its free-flow time (the
/// shortest time from where the vehicle stood to its target with no other vehicle on the floor) and where its
/// time went (moving, turning, and three kinds of standing still). It only observes the simulator after each
/// physics step and changes nothing in the run (same final state hash with and without it).
#include <string>
#include <vector>

#include "src/core/discrete.hpp"
#include "src/core/grid.hpp"
#include "src/sim/simulator.hpp"

namespace hw {

/// Fewest moves plus 90° turns from `from` to any orientation on cell `to` with no other vehicle on the floor
/// (breadth-first over (cell, orientation): a move is one cell along the current axis, either way; a turn toggles
/// H/V in place). In unit time (1 cell/s, 1 s per turn) this is the free-flow mission time in seconds. -1 if `to`
/// cannot be reached; 0 if `from` is on `to`.
int free_flow_steps(const Grid& grid, DiscreteState from, Cell to);

/// One completed mission.
struct MissionRecord {
  int vehicle = -1;            ///< vehicle index
  double start_s = 0.0;        ///< when it got this target (its previous mission ended, or 0), s
  double end_s = 0.0;          ///< when it completed the mission (at rest on the target), s
  DiscreteState from;          ///< cell and orientation at start_s
  Cell target;                 ///< the mission's target cell
  int free_flow_steps = 0;     ///< free_flow_steps(grid, from, target): moves + turns, = s in unit time
  double cells = 0.0;          ///< distance driven, cells
  double moving_s = 0.0;       ///< time with linear speed != 0, s
  double turning_s = 0.0;      ///< time with rotational speed != 0 (and no linear speed), s
  double idle_s = 0.0;         ///< at rest with no trajectory (waiting for a hub round to plan; also while failed), s
  double waiting_s = 0.0;      ///< at rest executing a planned Wait, s
  double blocked_s = 0.0;      ///< at rest inside a leg or turn (waiting for the hub's grant of the next cells), s
};

/// Collects MissionRecords of one run by looking at the world state after every physics step.
class MissionLog {
 public:
  /// Starts every vehicle's first mission at the simulator's current state (call before the first step).
  explicit MissionLog(const Simulator& sim);
  /// Accounts for the physics step just taken (dt = the scenario's dt) and closes the missions completed in it.
  void observe(const Simulator& sim);
  /// The missions completed so far, in order of completion (vehicle order within a step).
  const std::vector<MissionRecord>& records() const { return done_; }
  /// The records as CSV text with a header line (columns as in MissionRecord; orientations H / V).
  std::string csv() const;

 private:
  void open(const Simulator& sim, int v);
  std::vector<MissionRecord> open_;  // per vehicle: its mission in progress
  std::vector<int> missions_;        // per vehicle: missions completed at the last observe
  std::vector<MissionRecord> done_;
};

}  // namespace hw
