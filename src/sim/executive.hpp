#pragma once
/// \file The vehicle executive: adopting plans, the controllers (what each vehicle asks of the dynamics), the
/// executors (arrivals at break points, ends of turns and waits, odometry) and the re-publishing of held-up
/// vehicles' trajectories.
#include <span>
#include <vector>

#include "src/core/planner.hpp"
#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// A vehicle held up this long behind its published times gets its trajectory re-published, s.
inline constexpr double kLateRepublish = 0.5;
/// At most this many segments end in one step (a leg, then a turn, ...): bounds the chaining loop.
inline constexpr int kMaxSegmentsPerStep = 4;

/// Moving: remaining distance of vehicle v to its leg's break point w along the direction of travel, cells.
double along_to_w(const SimModel& m, const WorldState& w, int v);

/// True when vehicle v should plan in this hub round: idle with a target, or stalled in a leg for t-hat.
bool wants_plan(const SimModel& m, const WorldState& w, int v);

/// A held-up vehicle (at rest inside a leg) falls behind its published times, and planners that predict
/// encounters (AHA) would no longer see it: re-publishes the rest of its trajectory timed from now when it is
/// more than kLateRepublish behind. The executed trajectory is untouched. Not done for a failed vehicle under
/// silent failures (`faults.visibility: silent`): nothing is sent on its behalf.
void refresh_estimate(const SimModel& m, WorldState& w, int v);

/// An early round of iterative planning: publishes the result so the others see it; executes nothing.
void publish_draft(WorldState& w, int v, PlanResult res);

/// The binding plan of vehicle v, planned from `start`: publishes and starts executing it; without a path the
/// vehicle waits where it is and retries after t-hat.
void adopt_plan(const SimModel& m, WorldState& w, int v, PlanResult res, DiscreteState start);

/// Ends vehicle v's trajectory (executed and published copy) at its next stop: the break point of the leg it is
/// driving, or the end of the turn it is making; there it finishes the trajectory (Idle) and plans again. Returns
/// false (and changes nothing) when it is doing neither or its trajectory already ends there.
bool end_at_next_stop(WorldState& w, int v);

/// Controllers: fills `goals` (one per vehicle) with what each vehicle asks of the dynamics this step.
void run_controllers(const SimModel& m, const WorldState& w, std::vector<MotionGoal>& goals);
/// The controllers of vehicles [begin, end) only (each reads the world and writes its own goal: ranges may run
/// concurrently).
void run_controllers(const SimModel& m, const WorldState& w, std::vector<MotionGoal>& goals, int begin, int end);

/// Executors, after the dynamics step: odometry, then the segments that ended (chained), starting the next ones;
/// `before` holds the states before the step.
void advance_executors(const SimModel& m, WorldState& w, std::span<const VehicleState> before);
/// The executors of vehicles [begin, end) only, in vehicle order; `before[v - begin]` is vehicle v's state before
/// the step. The executors of consecutive ranges in order do exactly what one call over all vehicles does: each
/// writes only its own vehicle's runtime, and what else it touches (the mission and fault streams, the longest
/// mission, the fault count, the hub's silent-since times) is read by no controller, dynamics step or safety check.
void advance_executors(const SimModel& m, WorldState& w, std::span<const VehicleState> before, int begin, int end);

}  // namespace hw
