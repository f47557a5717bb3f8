#include "src/sim/executive.hpp"

#include <algorithm>
#include <cmath>

#include "src/sim/faults.hpp"
#include "src/sim/missions.hpp"

namespace hw {
namespace {

constexpr double kTimeEps = 1e-9;  // slack when comparing event times with the clock, s

void finish_trajectory(const SimModel& m, WorldState& w, int v) {
  w.vehicles[v].mode = Mode::Idle;
  complete_mission_if_arrived(m, w, v);
  w.vehicles[v].next_plan_at = w.time;
}

/// Starts the segment at step k of vehicle v's trajectory (a wait, a turn or a leg), or finishes the trajectory.
void start_segment(const SimModel& m, WorldState& w, int v) {
  VehicleRuntime& r = w.vehicles[v];
  const auto& st = r.traj.steps;
  if (r.k + 1 >= st.size()) {
    finish_trajectory(m, w, v);
    return;
  }
  const TrajStep& cur = st[r.k];
  switch (cur.d) {
    case Decision::Wait:
      r.mode = Mode::Waiting;
      r.wait_until = w.time + cur.wait;
      return;
    case Decision::Rot:
      r.mode = Mode::Rotating;
      r.rotate_to = orient_angle(toggled(cur.s.r));
      return;
    default: {
      std::size_t e = r.k;
      while (!ends_leg(r.traj, e)) ++e;
      r.leg_end = e + 1;
      r.leg.clear();
      for (std::size_t k = r.k; k <= r.leg_end; ++k) r.leg.push_back(m.grid.index(st[k].s.cell));
      r.aim = 0;
      r.aim_cell = st[r.k].s.cell;
      r.w_cell = st[r.leg_end].s.cell;
      r.leg_d = cur.d;
      r.leg_r = cur.s.r;
      r.mode = Mode::Moving;
      r.still_since = w.time;
      return;
    }
  }
}

}  // namespace

double along_to_w(const SimModel& m, const WorldState& w, int v) {
  const VehicleRuntime& r = w.vehicles[v];
  const VehicleState& s = w.states[v];
  const Cell wc = r.w_cell;  // == m.grid.cell(r.leg.back())
  const Dir d = move_dir(r.leg_d);
  const int sign = (d == Dir::E || d == Dir::N) ? 1 : -1;
  return is_horizontal(d) ? m.grid.ahead(s.x, cell_centre(wc.i), sign) : m.grid.ahead(s.y, cell_centre(wc.j), sign);
}

bool wants_plan(const SimModel& m, const WorldState& w, int v) {
  const VehicleRuntime& r = w.vehicles[v];
  if (!r.active || !r.has_target || w.time < r.next_plan_at) return false;
  if (r.mode == Mode::Idle) return true;
  // Stalled: in a leg, at rest, not moved for t-hat.
  return r.mode == Mode::Moving && w.states[v].v == 0.0 && w.time - r.still_since >= m.opt.replan_after - kTimeEps;
}

void refresh_estimate(const SimModel& m, WorldState& w, int v) {
  const VehicleRuntime& r = w.vehicles[v];
  if (r.mode != Mode::Moving || w.states[v].v != 0.0 || r.leg.size() < 2) return;
  if (!r.active && m.sc.faults.visibility == FailureVisibility::Silent) return;  // silent: nothing is sent for it
  const int n = static_cast<int>(r.leg.size()) - 1;
  const int done = std::clamp(static_cast<int>(std::lround(n - along_to_w(m, w, v))), 0, n);  // cells of the leg
  const std::size_t k = r.k + done;
  const std::size_t offset = w.pub_offset[v];
  const Trajectory& pub = w.hub.trajectory(v);
  if (k + 1 >= r.traj.steps.size() || k < offset || k - offset >= pub.steps.size()) return;
  if (w.time - pub.steps[k - offset].t <= kLateRepublish) return;
  Trajectory tail;
  tail.steps.assign(r.traj.steps.begin() + static_cast<std::ptrdiff_t>(k), r.traj.steps.end());
  retime(tail, w.time, m.sc.limits);
  w.hub.publish(v, std::move(tail));
  w.pub_offset[v] = k;
}

void publish_draft(WorldState& w, int v, PlanResult res) {
  VehicleRuntime& r = w.vehicles[v];
  if (res.found && !res.trajectory.steps.empty()) {
    ++r.plans;
    w.hub.publish(v, std::move(res.trajectory));
  } else {
    ++r.failed_plans;
  }
}

void adopt_plan(const SimModel& m, WorldState& w, int v, PlanResult res, DiscreteState start) {
  VehicleRuntime& r = w.vehicles[v];
  if (!res.found || res.trajectory.steps.empty()) {
    // No path within the search bound: wait where we are and retry later.
    ++r.failed_plans;
    r.mode = Mode::Idle;
    r.next_plan_at = w.time + m.opt.replan_after;
    Trajectory stay;
    stay.steps.push_back({start, w.time, Decision::Wait, 0.0});
    w.hub.publish(v, stay);
    r.traj = std::move(stay);
    return;
  }
  ++r.plans;
  w.hub.publish(v, res.trajectory);
  w.pub_offset[v] = 0;
  r.traj = std::move(res.trajectory);
  r.k = 0;
  r.still_since = w.time;
  start_segment(m, w, v);
}

bool end_at_next_stop(WorldState& w, int v) {
  VehicleRuntime& r = w.vehicles[v];
  std::size_t end = 0;  // index of the step to end at
  if (r.mode == Mode::Moving) {
    end = r.leg_end;
  } else if (r.mode == Mode::Rotating) {
    end = r.k + 1;
  } else {
    return false;
  }
  auto& st = r.traj.steps;
  if (end + 1 >= st.size()) return false;
  st.resize(end + 1);
  st.back().d = Decision::Wait;
  st.back().wait = 0.0;
  const std::size_t off = w.pub_offset[v];
  const Trajectory& pub = w.hub.trajectory(v);
  if (end >= off && end - off < pub.steps.size()) {
    Trajectory cut;
    cut.steps.assign(pub.steps.begin(), pub.steps.begin() + static_cast<std::ptrdiff_t>(end - off + 1));
    cut.steps.back().d = Decision::Wait;
    cut.steps.back().wait = 0.0;
    w.hub.publish(v, std::move(cut));
  }
  return true;
}

void run_controllers(const SimModel& m, const WorldState& w, std::vector<MotionGoal>& goals) {
  run_controllers(m, w, goals, 0, m.sc.vehicle_count);
}

void run_controllers(const SimModel& m, const WorldState& w, std::vector<MotionGoal>& goals, int begin, int end) {
  for (int v = begin; v < end; ++v) {
    const VehicleRuntime& r = w.vehicles[v];
    const VehicleState& s = w.states[v];
    MotionGoal& g = goals[v];
    const RogueKind rogue = rogue_kind(w, v);
    if (rogue == RogueKind::StuckThrottle) {  // the drive ignores the controller from now on
      const RogueState& rs = w.rogue[v];
      g = {MotionGoal::Kind::Throttle, rs.throttle_axis, rs.throttle_sign, s.x, s.y, s.theta};
      continue;
    }
    switch (r.mode) {
      case Mode::Moving: {
        const Cell a = r.aim_cell;  // == m.grid.cell(r.leg[r.aim]), without touching the heap
        const Dir d = move_dir(r.leg_d);
        const Orient ax = r.leg_r;
        g = {MotionGoal::Kind::Translate, ax, (d == Dir::E || d == Dir::N) ? 1 : -1, cell_centre(a.i),
             cell_centre(a.j), orient_angle(ax)};
        break;
      }
      case Mode::Rotating: {
        const Cell here = m.grid.cell_at(s.x, s.y);
        g = {MotionGoal::Kind::Rotate, orient_of(s.theta), 1, cell_centre(here.i), cell_centre(here.j), r.rotate_to};
        break;
      }
      default: {
        const Cell here = m.grid.cell_at(s.x, s.y);
        g = {MotionGoal::Kind::Hold, orient_of(s.theta), 1, cell_centre(here.i), cell_centre(here.j),
             orient_angle(orient_of(s.theta))};
        break;
      }
    }
    if (rogue == RogueKind::NoBrakes) g.brake_fraction = w.rogue[v].brake_fraction;
  }
}

void advance_executors(const SimModel& m, WorldState& w, std::span<const VehicleState> before) {
  advance_executors(m, w, before, 0, m.sc.vehicle_count);
}

void advance_executors(const SimModel& m, WorldState& w, std::span<const VehicleState> before, int begin, int end) {
  const double tol = m.arrive_tol;
  const double rest = m.rest_tol;
  for (int v = begin; v < end; ++v) {
    VehicleRuntime& r = w.vehicles[v];
    const VehicleState& s = w.states[v];
    const VehicleState& b = before[v - begin];
    const double moved = std::abs(m.grid.delta(b.x, s.x)) + std::abs(m.grid.delta(b.y, s.y));
    r.odometer += moved;
    if (!r.active) continue;  // a failed vehicle's executive is frozen: it only comes to rest
    r.active_time += m.sc.dt;
    r.active_distance += moved;
    // Chain segments that end this step (a turn may start right after a leg ends).
    for (int chained = 0; chained < kMaxSegmentsPerStep; ++chained) {
      bool done = false;
      switch (r.mode) {
        case Mode::Moving:
          // A vehicle that ignores reservations aims at its break point w whatever it holds.
          if (rogue_kind(w, v) == RogueKind::IgnoresReservations) r.aim = static_cast<int>(r.leg.size()) - 1;
          if (r.aim + 1 == static_cast<int>(r.leg.size())) r.aim_cell = r.w_cell;  // the copy of leg[aim]
          if (moved > tol || std::abs(s.v) > rest) r.still_since = w.time;
          done = r.aim + 1 == static_cast<int>(r.leg.size()) && std::abs(along_to_w(m, w, v)) <= tol &&
                 std::abs(s.v) <= rest;
          if (done) r.k = r.leg_end;
          break;
        case Mode::Rotating:
          done = std::abs(s.theta - r.rotate_to) <= tol && std::abs(s.omega) <= rest;
          if (done) ++r.k;
          break;
        case Mode::Waiting:
          done = w.time >= r.wait_until - kTimeEps;
          if (done) ++r.k;
          break;
        case Mode::Idle:
          break;
      }
      if (!done) break;
      start_segment(m, w, v);
    }
  }
}

}  // namespace hw
