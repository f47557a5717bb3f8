#pragma once
/// \file Stall priority (a stall group resolved before it is reported): a vehicle that has not got closer to its
/// target for `priority_after` s gets priority, oldest first (then by index). It plans ignoring every vehicle of
/// lower priority (PlanRequest::priority) and keeping clear of those above it; every other vehicle whose published
/// trajectory meets a priority vehicle's within kYieldWindow re-plans at once, with the priority vehicles as hard
/// constraints (PlanRequest::yield_to), and so backs off or waits out of its way. A vehicle that cannot re-plan
/// now (driving, turning) ends its trajectory at its next stop and re-plans there. All of it goes through the
/// hub: plans are published, cells are reserved as always. A vehicle at rest on a priority vehicle's path is pushed
/// off it instead of re-planning (plan_push): it and the vehicles at rest between it and the nearest free cell off
/// every priority path shift along one route, each into the next one's cell and the front one into that free cell
/// (PIBT-like priority inheritance with back-off, as deep as kRefugeDepth cells).
#include <span>
#include <vector>

#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// Meetings with a priority vehicle's published trajectory are looked for this far ahead, s.
inline constexpr double kYieldWindow = 15.0;
/// At most this many vehicles re-plan to yield in one hub round (bounds the planning time of a round).
inline constexpr int kMaxYieldPlans = 8;
/// At most this many vehicles are pushed off priority paths in one hub round.
inline constexpr int kMaxPushes = 16;
/// A vehicle pushed off a priority vehicle's path looks for a free cell off it at most this many cells away (the
/// route of the push, through the cells of the vehicles pushed on ahead of it).
inline constexpr int kRefugeDepth = 12;
/// A push's breadth-first search visits at most this many cells (bounds its cost on a crowded floor).
inline constexpr int kPushSearchCells = 256;
/// A pushed vehicle waits this long in its refuge before it plans again, s.
inline constexpr double kRefugeWait = 2.0;

/// A vehicle that must yield, and the priority vehicle it meets.
struct Yielder {
  int vehicle = -1;  ///< the vehicle that yields
  int to = -1;       ///< the priority vehicle whose trajectory it meets
};

/// One vehicle's part in a push: the trajectory (from now) that it adopts.
struct Push {
  int vehicle = -1;       ///< the vehicle moved
  Trajectory trajectory;  ///< along the push's route to the next pushed vehicle's cell (or the refuge), then a wait
};

/// True if vehicle v can plan from where it stands now: active, with a target, at rest and not turning (idle,
/// waiting, or held up inside a leg).
bool can_plan_now(const WorldState& w, int v);

/// The priority order of one hub round and the vehicles that must yield.
class StallPriority {
 public:
  /// Recomputes the order from the progress clocks: vehicles without progress for `after` s (active, with a
  /// target), oldest first, then by index, at most m.opt.priority_max (`planner.NAME.priority_max`); clears
  /// priority_planned of those that lost it. With m.opt.priority_release > 0 (`planner.NAME.priority_release`) a
  /// vehicle that has got closer to its target within the last priority_release s (though not closer than its best:
  /// one sent round and driving back) is passed over, so the slot goes to a vehicle that stands. With
  /// m.opt.priority_mission_after > 0 a vehicle on its current mission that long is eligible too (until it arrives),
  /// ranked by when it became eligible: mission_since + priority_mission_after - after, or its last progress.
  void update(const SimModel& m, WorldState& w, double after);
  /// True if vehicle v has got closer to its target within the last m.opt.priority_release s, counted from its
  /// distance to go when it went `after` s without progress (the run's own best is not reached yet); updated by
  /// update(). Always false with priority_release 0.
  bool driving_back(const WorldState& w, int v) const;
  /// Records the cells (dense) each priority vehicle's published trajectory passes from now to kYieldWindow
  /// ahead, in order, each once (call after the priority vehicles have planned).
  void record_paths(const SimModel& m, const WorldState& w);
  /// The cells recorded for priority vehicle u by record_paths (empty without priority).
  std::span<const int> path(int u) const;
  /// A push (PIBT-like priority inheritance with back-off): vehicle x stands at rest on the recorded path of
  /// priority vehicle u (not in u's own cell). Searches breadth-first (N, S, E, W; at most kRefugeDepth cells deep,
  /// kPushSearchCells cells in all) for the nearest refuge: a cell nobody holds or occupies, on none of the paths of
  /// the vehicles x yields to. The route may pass free cells and the cells of vehicles that can be pushed
  /// (pushable), never a priority vehicle's cell. Every vehicle on the route, x first, moves along it into the cell
  /// of the next one on it, the last one into the refuge, and waits there kRefugeWait s; so the cells held stay
  /// held, x's cell is freed and the refuge is taken. Fills `out` front first (the vehicle entering the refuge
  /// first, x last). Returns false (out empty) when x is not on u's path or no refuge is in reach.
  bool plan_push(const SimModel& m, const WorldState& w, int x, int u, std::vector<Push>& out) const;
  /// True if vehicle q may be pushed now: active, at rest and able to plan (can_plan_now), without priority, the
  /// only vehicle in and holding its cell, and not still carrying out an earlier push (pushing).
  bool pushable(const WorldState& w, int q) const;
  /// Records that vehicle v has just adopted its part of a push (call after adopt_plan).
  void note_push(WorldState& w, int v);
  /// True while vehicle v carries out the push it adopted last: it has not planned since and is not idle.
  bool pushing(const WorldState& w, int v) const;
  /// The priority vehicles, highest first.
  std::span<const int> order() const { return order_; }
  /// Rank of v in order() (0 = highest), or -1 without priority.
  int rank(int v) const;
  /// The vehicles v yields to: those ranked above it, or all priority vehicles if v has none.
  std::span<const int> yield_to(int v) const;
  /// Vehicles (other than the priority vehicles ranked at or above the one met) whose published stays meet a
  /// priority vehicle's published trajectory within kYieldWindow, in rank order of the vehicle met, then in
  /// order along its trajectory, and then those standing at rest (can_plan_now) in a cell of its recorded path
  /// whose published stays do not show it (e.g. one waiting for a cell that will not be freed); each listed once.
  void find_yielders(const SimModel& m, const WorldState& w, std::vector<Yielder>& out) const;

 private:
  std::vector<int> order_;
  std::vector<std::vector<int>> paths_;  // per rank: recorded path cells
  std::vector<int> rank_;  // per vehicle, -1 without priority
};

}  // namespace hw
