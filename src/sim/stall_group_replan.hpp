#pragma once
/// \file Joint windowed re-plan of a stall group (`planner.NAME.group_replan`, unit time only): the vehicles at rest
/// within kGroupRadius cells of a vehicle that has not got closer to its target for kGroupAfter s (at most
/// kGroupMaxVehicles, the stuck vehicle first) are planned together over a window of kGroupWindow s on the unit-time
/// grid: prioritized space-time A* (each member keeps clear of the members planned before it and of every other
/// vehicle's published stays, the cells reserved or occupied by others at planning time included), and when a member
/// finds no plan it moves to the front of the order and the search starts again; one that fails a second time leaves
/// the group and stands where it is (at most kGroupOrders orders, kGroupNodes expanded nodes in all). The plans are adopted only if together they bring the members closer to their
/// targets (sum of the distances to go at the window's end below the sum now). They are published and reserved like
/// any plan: nothing moves without the hub's grant. A pure function of the world state.
#include <functional>
#include <vector>

#include "src/core/trajectory.hpp"
#include "src/sim/sim_model.hpp"
#include "src/sim/stall_priority.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// A vehicle without progress for this long seeds a group, s.
inline constexpr double kGroupAfter = 20.0;
/// At most this many vehicles are planned together.
inline constexpr int kGroupMaxVehicles = 10;
/// Members stand at most this many cells (breadth-first over free cells) from the seed.
inline constexpr int kGroupRadius = 3;
/// The joint plan covers this long from now, s.
inline constexpr double kGroupWindow = 15.0;
/// At most this many search nodes are expanded for one group, over all orders.
inline constexpr long kGroupNodes = 6000;
/// At most this many member orders are tried for one group.
inline constexpr int kGroupOrders = 8;
/// A vehicle seeds a group at most once in this long, s.
inline constexpr double kGroupCooldown = 10.0;
/// At most this many groups are re-planned in one hub round.
inline constexpr int kGroupsPerRound = 2;
/// Other vehicles' published stays are widened by this before the overlap test, s.
inline constexpr double kGroupMargin = 0.25;
/// A member's plan that ends in waits keeps at most this long of them (then it plans as usual), s.
inline constexpr double kGroupFinalWait = 2.0;

/// A joint plan: one trajectory (from now) per member.
struct GroupPlan {
  std::vector<int> vehicles;             ///< the members, in the order of the plan that was found
  std::vector<Trajectory> trajectories;  ///< one per member, from its cell now
  long expanded = 0;                     ///< search nodes expanded
  int orders = 0;                        ///< member orders tried
};

/// True if vehicle v may join a group now: active, with a target, at rest and able to plan, the only vehicle in and
/// holding its cell, and not carrying out a push (StallPriority::pushing).
bool group_member_ok(const WorldState& w, const StallPriority& prio, int v);

/// The group around `seed` (which must be group_member_ok): the seed, then the vehicles that may join standing within
/// kGroupRadius cells of it, nearest first (breadth-first, N, S, E, W), at most kGroupMaxVehicles.
std::vector<int> collect_group(const SimModel& m, const WorldState& w, const StallPriority& prio, int seed);

/// Searches a joint plan for `members` (their order is the first one tried). Returns false if no order gave a plan
/// within the bounds or the plan brings the members no closer together; else fills `out`.
bool search_group(const SimModel& m, const WorldState& w, const std::vector<int>& members, GroupPlan& out);

/// The seeds of one hub round: vehicles without progress for kGroupAfter s that may join a group and have not seeded
/// one within kGroupCooldown, oldest first (then by index).
class StallGroupReplan {
 public:
  /// Searches the joint plans of this round (at most kGroupsPerRound groups, no vehicle in two) and hands each one
  /// to `adopt` as soon as it is found (which publishes and reserves it, so the next group's search sees it); records
  /// the seeds tried. Returns the groups adopted.
  int plan_round(const SimModel& m, WorldState& w, const StallPriority& prio,
                 const std::function<void(const GroupPlan&)>& adopt);
  /// Groups searched so far (each one a search, adopted or not).
  long searched() const { return searched_; }
  /// Groups adopted so far.
  long adopted() const { return adopted_; }
  /// Vehicles that adopted a part of a joint plan so far.
  long members_adopted() const { return members_; }

 private:
  long searched_ = 0, adopted_ = 0, members_ = 0;
};

}  // namespace hw
