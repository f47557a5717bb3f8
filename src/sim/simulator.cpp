#include "src/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "src/core/footprint.hpp"

namespace hw {
namespace {

double centre(int i) { return i + 0.5; }

}  // namespace

Simulator::Simulator(const Scenario& scenario, std::unique_ptr<Planner> planner, PlannerOptions options,
                     std::unique_ptr<Dynamics> dynamics)
    : sc_(scenario),
      grid_(scenario.make_grid()),
      hub_(grid_, scenario.vehicle_count),
      planner_(std::move(planner)),
      opt_(options),
      dyn_(std::move(dynamics)),
      monitor_(grid_, scenario.footprint, scenario.limits, scenario.vehicle_count) {
  round_steps_ = std::max(1L, std::lround(sc_.hub_period / sc_.dt));
  w_.rng = Rng(sc_.seed);
  w_.fault_rng = Rng(sc_.seed ^ 0x5EED0FFA17ull);
  const int n = sc_.vehicle_count;
  w_.states.resize(n);
  w_.vehicles.resize(n);
  goals_.resize(n);
  occupant_cells_.assign(n, -1);
  if (!sc_.vehicles.empty()) {
    for (int v = 0; v < n; ++v) {
      const VehicleDef& d = sc_.vehicles[v];
      w_.states[v] = {centre(d.start.i), centre(d.start.j), orient_angle(d.heading), 0.0, 0.0};
    }
  } else {
    // Distinct random start cells (partial Fisher-Yates over free cells), random orientation.
    std::vector<int> free;
    if (sc_.starts == StartCells::Homes) {
      free = sc_.homes;  // missions.starts: homes
    } else {
      for (int c = 0; c < grid_.cells(); ++c)
        if (!grid_.blocked(grid_.cell(c))) free.push_back(c);
    }
    for (int v = 0; v < n; ++v) {
      const std::size_t k = v + w_.rng.below(free.size() - v);
      std::swap(free[v], free[k]);
      const Cell c = grid_.cell(free[v]);
      const Orient r = w_.rng.below(2) ? Orient::V : Orient::H;
      w_.states[v] = {centre(c.i), centre(c.j), orient_angle(r), 0.0, 0.0};
    }
  }
  for (int v = 0; v < n; ++v) {
    const VehicleState& s = w_.states[v];
    const int c = grid_.index(grid_.cell_at(s.x, s.y));
    hub_.request(v, std::span<const int>(&c, 1));
    draw_target(v);
    note_progress(v);
  }
  dyn_->reset(w_.states);
}

void Simulator::draw_target(int v) {
  VehicleRuntime& r = w_.vehicles[v];
  const VehicleState& s = w_.states[v];
  const Cell here = grid_.cell_at(s.x, s.y);
  if (!sc_.vehicles.empty() && !sc_.vehicles[v].random_targets) {
    const auto& list = sc_.vehicles[v].targets;
    r.has_target = r.next_target < list.size();
    if (r.has_target) r.target = list[r.next_target++];
    return;
  }
  if (sc_.targets == TargetCells::Endpoints) {
    // Uniform over the map's endpoint cells other than the current one.
    for (;;) {
      const Cell c = grid_.cell(sc_.endpoints[w_.rng.below(sc_.endpoints.size())]);
      if (c == here) continue;
      r.target = c;
      r.has_target = true;
      return;
    }
  }
  // Uniform over free cells other than the current one.
  for (;;) {
    const Cell c = grid_.cell(static_cast<int>(w_.rng.below(grid_.cells())));
    if (c == here || grid_.blocked(c)) continue;
    r.target = c;
    r.has_target = true;
    return;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Hub round: planners, then reservations, each in the hub's fixed order.

void Simulator::hub_round() {
  hub_.set_now(w_.time);
  for (int v = 0; v < sc_.vehicle_count; ++v) {
    const VehicleState& s = w_.states[v];
    occupant_cells_[v] = grid_.index(grid_.cell_at(s.x, s.y));
  }
  hub_.set_occupants(occupant_cells_);
  update_faults();
  // Planning phase (in the hub's order): congestion levels, fresh estimates of blocked vehicles, then planning.
  if (opt_.congestion) update_congestion();
  planning_.clear();
  for (int v = 0; v < sc_.vehicle_count; ++v) refresh_estimate(v);
  for (int v = 0; v < sc_.vehicle_count; ++v)
    if (wants_plan(v)) planning_.push_back(v);
  // Iterative planning (paper Sec. 6): vehicles planning in the same round first plan and publish with the
  // conflict costs scaled down, then again with the costs raised a step each round; the last round is binding.
  const int rounds = planning_.size() >= 2 ? opt_.iterative_rounds : 1;
  const double step = opt_.iterative_step > 0.0 ? opt_.iterative_step : (rounds > 1 ? 1.0 / (rounds - 1) : 1.0);
  for (int k = 0; k + 1 < rounds; ++k)
    for (int v : planning_) plan_vehicle(v, std::min(1.0, k * step), false);
  // A vehicle reserves right after it has planned (paper Sec. 4.2: "The vehicles proceed to reserving space
  // immediately after planning"), so the next planner in the order sees its new reservation. Calling
  // reserve_vehicle twice in a round is harmless: the second call asks for the same cells.
  // A plan that starts with a turn reserves nothing new, so its cell after the turn is claimed too for the rest of
  // the planning phase (the reservation phase below releases it again while the vehicle turns): this is what
  // breaks the symmetry of a head-on re-plan for RBA (paper Fig. 7a).
  for (int v : planning_) {
    plan_vehicle(v, 1.0, true);
    reserve_vehicle(v);
    const VehicleRuntime& r = w_.vehicles[v];
    if (r.mode == Mode::Rotating && r.k + 2 < r.traj.steps.size() && is_move(r.traj.steps[r.k + 1].d)) {
      const int next = grid_.index(r.traj.steps[r.k + 2].s.cell);
      hub_.request(v, std::span<const int>(&next, 1));
    }
  }
  process_due_requests();
  for (int v = 0; v < sc_.vehicle_count; ++v)
    if (w_.vehicles[v].active) reserve_vehicle(v);
  if (round_ % 10 == 0) update_stalls();
  ++round_;
}

// ---------------------------------------------------------------------------------------------------------------
// Faults: failed vehicles stop inside their reservation and fall silent; a late hub; lost messages.

void Simulator::fail_vehicle(int v, double duration) {
  VehicleRuntime& r = w_.vehicles[v];
  if (!r.active) return;
  r.active = false;
  r.inactive_until = w_.time + duration;
  ++r.failures;
  ++w_.faults_injected;
}

void Simulator::update_faults() {
  const FaultsDef& f = sc_.faults;
  if (!f.any()) return;
  for (const FailureDef& d : f.failures) {
    // Scheduled failures fire in the round that contains their time.
    if (d.at <= w_.time + 1e-9 && d.at > w_.time - sc_.hub_period + 1e-9) fail_vehicle(d.vehicle, d.duration);
  }
  const double p = f.random_rate * sc_.hub_period;
  for (int v = 0; v < sc_.vehicle_count; ++v) {
    VehicleRuntime& r = w_.vehicles[v];
    if (!r.active && w_.time >= r.inactive_until - 1e-9) {
      r.active = true;  // back: it resumes its leg from where it stopped
      r.still_since = w_.time;
      note_progress(v);
    }
    if (p > 0 && r.active && w_.fault_rng.uniform() < p) fail_vehicle(v, f.random_duration);
  }
}

void Simulator::process_due_requests() {
  if (pending_.empty()) return;
  // Answer, in arrival order, every request whose delay is over.
  std::size_t keep = 0;
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    if (pending_[k].due_round <= round_) {
      hub_.request(pending_[k].vehicle, pending_[k].cells);
    } else {
      pending_[keep++] = std::move(pending_[k]);
    }
  }
  pending_.resize(keep);
}

// ---------------------------------------------------------------------------------------------------------------
// Stall detector: groups of neighbouring vehicles that have not got closer to their targets for a while.

void Simulator::note_progress(int v) {
  VehicleRuntime& r = w_.vehicles[v];
  const VehicleState& s = w_.states[v];
  r.best_distance = r.has_target ? grid_.manhattan(grid_.cell_at(s.x, s.y), r.target) : 0;
  r.last_progress = w_.time;
}

void Simulator::update_stalls() {
  const double after = sc_.monitor.stall_after;
  const int n = sc_.vehicle_count;
  auto stalled = [&](int v) {
    const VehicleRuntime& r = w_.vehicles[v];
    return r.active && r.has_target && w_.time - r.last_progress >= after;
  };
  for (int v = 0; v < n; ++v) {
    VehicleRuntime& r = w_.vehicles[v];
    const VehicleState& s = w_.states[v];
    if (!r.active || !r.has_target) {
      r.last_progress = w_.time;
    } else {
      const int d = grid_.manhattan(grid_.cell_at(s.x, s.y), r.target);
      if (d < r.best_distance) {
        r.best_distance = d;
        r.last_progress = w_.time;
      }
    }
    if (r.stall_event >= 0 && !stalled(v)) {
      StallEvent& e = w_.stalls[r.stall_event];
      if (--e.open == 0) e.cleared_s = w_.time;
      r.stall_event = -1;
    }
  }
  // New stalled vehicles join the event of a stalled neighbour, or open a new one with their stalled neighbours.
  std::vector<int> group;
  for (int v = 0; v < n; ++v) {
    if (!stalled(v) || w_.vehicles[v].stall_event >= 0) continue;
    group.assign(1, v);
    int event = -1;
    for (std::size_t k = 0; k < group.size(); ++k) {
      const VehicleState& s = w_.states[group[k]];
      const Cell c = grid_.cell_at(s.x, s.y);
      for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
        Cell nb;
        if (!grid_.neighbor(c, d, nb)) continue;
        const int u = hub_.occupant(grid_.index(nb));
        if (u < 0 || !stalled(u)) continue;
        if (w_.vehicles[u].stall_event >= 0) {
          event = w_.vehicles[u].stall_event;
          continue;
        }
        if (std::find(group.begin(), group.end(), u) == group.end()) group.push_back(u);
      }
    }
    if (event < 0) {
      if (w_.stalls.size() >= 10000) return;  // bound the report
      event = static_cast<int>(w_.stalls.size());
      w_.stalls.push_back({w_.time, -1.0, {}, {}, 0});
    }
    StallEvent& e = w_.stalls[event];
    for (int u : group) {
      const VehicleState& s = w_.states[u];
      if (std::find(e.vehicles.begin(), e.vehicles.end(), u) == e.vehicles.end()) {  // a vehicle may rejoin
        e.vehicles.push_back(u);
        e.cells.push_back(grid_.cell_at(s.x, s.y));
      }
      ++e.open;
      w_.vehicles[u].stall_event = event;
    }
  }
}

bool Simulator::wants_plan(int v) const {
  const VehicleRuntime& r = w_.vehicles[v];
  if (!r.active || !r.has_target || w_.time < r.next_plan_at) return false;
  if (r.mode == Mode::Idle) return true;
  // Stalled: in a leg, at rest, not moved for t-hat.
  return r.mode == Mode::Moving && w_.states[v].v == 0.0 && w_.time - r.still_since >= opt_.replan_after - 1e-9;
}

void Simulator::update_congestion() {
  // dc/dt = (-c + c_max * c_in) / tau per cell, c_in = 1 while a stopped vehicle is in the cell; integrated
  // exactly over one hub period with c_in held constant.
  const double decay = std::exp(-sc_.hub_period / opt_.congestion_tau);
  stopped_in_.assign(grid_.cells(), 0);
  const double rest = dyn_->rest_tol();
  for (int v = 0; v < sc_.vehicle_count; ++v)
    if (std::abs(w_.states[v].v) <= rest) stopped_in_[occupant_cells_[v]] = 1;
  std::span<double> c = hub_.congestion_mut();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double target = stopped_in_[k] ? opt_.congestion_c_max : 0.0;
    c[k] = target + (c[k] - target) * decay;
  }
}

void Simulator::refresh_estimate(int v) {
  // A vehicle held up by the reservations (at rest inside a leg) falls behind its published times, and planners
  // that predict encounters (AHA) would no longer see it. Re-publish the rest of its trajectory timed from now
  // whenever it is more than kLate behind. The executed trajectory (r.traj) is untouched.
  constexpr double kLate = 0.5;  // s
  if (pub_offset_.size() != w_.vehicles.size()) pub_offset_.assign(w_.vehicles.size(), 0);
  const VehicleRuntime& r = w_.vehicles[v];
  if (r.mode != Mode::Moving || w_.states[v].v != 0.0 || r.leg.size() < 2) return;
  const int n = static_cast<int>(r.leg.size()) - 1;
  const int m = std::clamp(static_cast<int>(std::lround(n - along_to_w(v))), 0, n);
  const std::size_t k = r.k + m;
  const Trajectory& pub = hub_.trajectory(v);
  if (k + 1 >= r.traj.steps.size() || k < pub_offset_[v] || k - pub_offset_[v] >= pub.steps.size()) return;
  if (w_.time - pub.steps[k - pub_offset_[v]].t <= kLate) return;
  Trajectory tail;
  tail.steps.assign(r.traj.steps.begin() + static_cast<std::ptrdiff_t>(k), r.traj.steps.end());
  retime(tail, w_.time, sc_.limits);
  hub_.publish(v, std::move(tail));
  pub_offset_[v] = k;
}

void Simulator::plan_vehicle(int v, double cost_scale, bool commit) {
  VehicleRuntime& r = w_.vehicles[v];
  const VehicleState& s = w_.states[v];
  PlanRequest req;
  req.vehicle = v;
  req.start = {grid_.cell_at(s.x, s.y), orient_of(s.theta)};
  req.goal = r.target;
  req.now = w_.time;
  req.state = s;
  req.limits = sc_.limits;
  req.cost_scale = cost_scale;
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult res = planner_->plan(req, hub_);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  plan_time_total_us_ += us;
  plan_time_max_us_ = std::max(plan_time_max_us_, us);
  if (!commit) {
    // An early round of iterative planning: publish so that the others see it, execute nothing yet.
    if (res.found && !res.trajectory.steps.empty()) {
      ++r.plans;
      hub_.publish(v, std::move(res.trajectory));
    } else {
      ++r.failed_plans;
    }
    return;
  }
  if (!res.found || res.trajectory.steps.empty()) {
    // No path within the search bound: wait where we are and retry later.
    ++r.failed_plans;
    r.mode = Mode::Idle;
    r.next_plan_at = w_.time + opt_.replan_after;
    Trajectory stay;
    stay.steps.push_back({req.start, w_.time, Decision::Wait, 0.0});
    hub_.publish(v, stay);
    r.traj = std::move(stay);
    return;
  }
  ++r.plans;
  hub_.publish(v, res.trajectory);
  if (pub_offset_.size() != w_.vehicles.size()) pub_offset_.assign(w_.vehicles.size(), 0);
  pub_offset_[v] = 0;
  r.traj = std::move(res.trajectory);
  r.k = 0;
  r.still_since = w_.time;
  start_segment(v);
}

void Simulator::start_segment(int v) {
  VehicleRuntime& r = w_.vehicles[v];
  const auto& st = r.traj.steps;
  if (r.k + 1 >= st.size()) {
    finish_trajectory(v);
    return;
  }
  const TrajStep& cur = st[r.k];
  switch (cur.d) {
    case Decision::Wait:
      r.mode = Mode::Waiting;
      r.wait_until = w_.time + cur.wait;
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
      for (std::size_t m = r.k; m <= r.leg_end; ++m) r.leg.push_back(grid_.index(st[m].s.cell));
      r.aim = 0;
      r.mode = Mode::Moving;
      r.still_since = w_.time;
      return;
    }
  }
}

void Simulator::finish_trajectory(int v) {
  VehicleRuntime& r = w_.vehicles[v];
  r.mode = Mode::Idle;
  const VehicleState& s = w_.states[v];
  if (r.has_target && grid_.cell_at(s.x, s.y) == r.target) {
    ++r.missions;
    r.last_arrival = w_.time;
    draw_target(v);
    note_progress(v);
    const int every = sc_.faults.every_missions;
    if (every > 0 && r.missions % every == 0) fail_vehicle(v, sc_.faults.every_duration);
  }
  r.next_plan_at = w_.time;
}

double Simulator::along_to_w(int v) const {
  // Remaining distance to the leg's break point w along the direction of travel, cells.
  const VehicleRuntime& r = w_.vehicles[v];
  const VehicleState& s = w_.states[v];
  const Cell wc = grid_.cell(r.leg.back());
  const Dir d = move_dir(r.traj.steps[r.k].d);
  const int sign = (d == Dir::E || d == Dir::N) ? 1 : -1;
  return is_horizontal(d) ? grid_.ahead(s.x, centre(wc.i), sign) : grid_.ahead(s.y, centre(wc.j), sign);
}

void Simulator::reserve_vehicle(int v) {
  VehicleRuntime& r = w_.vehicles[v];
  const VehicleState& s = w_.states[v];
  footprint_cells(grid_, sc_.footprint, s.x, s.y, s.theta, keep_);
  if (r.mode == Mode::Moving) {
    const Limits& lim = sc_.limits;
    const int n = static_cast<int>(r.leg.size()) - 1;
    const double to_w = along_to_w(v);
    const double progress = n - to_w;  // cells travelled along the leg
    const int m = std::clamp(static_cast<int>(std::floor(progress + 0.5)), 0, n);
    const double lookahead = lim.v_max * lim.v_max / (2.0 * lim.u_max) + 2.0 * sc_.hub_period * lim.v_max + 0.5;
    const double gd = std::min(lookahead, std::max(to_w, 0.0));  // |q - g|
    const int g_cell = std::clamp(static_cast<int>(std::floor(progress + gd + 0.5)), 0, n);
    const FaultsDef& f = sc_.faults;
    bool reply_lost = false;
    if (!hub_.holds(v, r.leg[g_cell])) {
      const int want = std::min(n, m + static_cast<int>(std::ceil(gd - 1e-9)));
      if (want > m) {
        const std::span<const int> cells(r.leg.data() + m + 1, want - m);
        if (f.hub_delay_rounds > 0) {
          pending_.push_back({round_ + f.hub_delay_rounds, v, {cells.begin(), cells.end()}});
          ++w_.faults_injected;
        } else {
          hub_.request(v, cells);
        }
        if (f.lost_grant > 0 && w_.fault_rng.uniform() < f.lost_grant) {
          reply_lost = true;  // the hub granted, but the vehicle never hears of it this round
          ++w_.faults_injected;
        }
      }
    }
    if (!reply_lost) {
      int aim = m;
      while (aim < n && hub_.holds(v, r.leg[aim + 1])) ++aim;
      r.aim = std::max(aim, r.aim);
    }
    for (int k = m; k <= r.aim; ++k) keep_.push_back(r.leg[k]);
  }
  if (sc_.faults.lost_release > 0 && w_.fault_rng.uniform() < sc_.faults.lost_release) {
    ++w_.faults_injected;  // the release message is lost: the hub keeps the cells until the next round
    return;
  }
  hub_.release_except(v, keep_);
}

// ---------------------------------------------------------------------------------------------------------------
// Controllers: what each vehicle asks of the dynamics this step.

void Simulator::controllers() {
  for (int v = 0; v < sc_.vehicle_count; ++v) {
    const VehicleRuntime& r = w_.vehicles[v];
    const VehicleState& s = w_.states[v];
    MotionGoal& g = goals_[v];
    const Cell here = grid_.cell_at(s.x, s.y);
    switch (r.mode) {
      case Mode::Moving: {
        const Cell a = grid_.cell(r.leg[r.aim]);
        const Dir d = move_dir(r.traj.steps[r.k].d);
        const Orient ax = r.traj.steps[r.k].s.r;
        g = {MotionGoal::Kind::Translate, ax, (d == Dir::E || d == Dir::N) ? 1 : -1, centre(a.i), centre(a.j),
             orient_angle(ax)};
        break;
      }
      case Mode::Rotating:
        g = {MotionGoal::Kind::Rotate, orient_of(s.theta), 1, centre(here.i), centre(here.j), r.rotate_to};
        break;
      default:
        g = {MotionGoal::Kind::Hold, orient_of(s.theta), 1, centre(here.i), centre(here.j),
             orient_angle(orient_of(s.theta))};
        break;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Executors: arrivals at break points, ends of turns and waits, odometry.

void Simulator::advance_executors(const std::vector<VehicleState>& before) {
  const double tol = dyn_->arrive_tol();
  const double rest = dyn_->rest_tol();
  for (int v = 0; v < sc_.vehicle_count; ++v) {
    VehicleRuntime& r = w_.vehicles[v];
    const VehicleState& s = w_.states[v];
    const double moved = std::abs(grid_.delta(before[v].x, s.x)) + std::abs(grid_.delta(before[v].y, s.y));
    r.odometer += moved;
    if (!r.active) continue;  // a failed vehicle's executive is frozen: it only comes to rest
    r.active_time += sc_.dt;
    r.active_distance += moved;
    // Chain segments that end this step (a turn may start right after a leg ends).
    for (int guard = 0; guard < 4; ++guard) {
      bool done = false;
      switch (r.mode) {
        case Mode::Moving:
          if (moved > tol || std::abs(s.v) > rest) r.still_since = w_.time;
          done = r.aim + 1 == static_cast<int>(r.leg.size()) && std::abs(along_to_w(v)) <= tol && std::abs(s.v) <= rest;
          if (done) r.k = r.leg_end;
          break;
        case Mode::Rotating:
          done = std::abs(s.theta - r.rotate_to) <= tol && std::abs(s.omega) <= rest;
          if (done) ++r.k;
          break;
        case Mode::Waiting:
          done = w_.time >= r.wait_until - 1e-9;
          if (done) ++r.k;
          break;
        case Mode::Idle:
          break;
      }
      if (!done) break;
      start_segment(v);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------

void Simulator::step() {
  if (w_.step % round_steps_ == 0) hub_round();
  controllers();
  before_ = w_.states;
  dyn_->step(goals_, sc_.dt, w_.states);
  ++w_.step;
  w_.time = static_cast<double>(w_.step) * sc_.dt;
  advance_executors(before_);
  const std::string first = monitor_.check(hub_, w_.states, w_.time, safety_);
  safety_.vehicle_contacts = dyn_->vehicle_contacts();
  const long every = std::max(1L, std::lround(sc_.monitor.timeline_period / sc_.dt));
  if (w_.step % every == 0) {
    TimelinePoint p;
    p.t = w_.time;
    for (const VehicleRuntime& r : w_.vehicles) {
      p.missions += r.missions;
      p.distance += r.active_distance;
      p.active += r.active ? 1 : 0;
    }
    p.violations = safety_.total();
    w_.timeline.push_back(p);
  }
  safety_.obstacle_contacts = dyn_->obstacle_contacts();
  if (strict_ && (!first.empty() || safety_.vehicle_contacts > 0 || safety_.obstacle_contacts > 0)) {
    throw SafetyAbort(first.empty() ? "vehicle contact in the physics backend at t=" + std::to_string(w_.time) + " s"
                                    : first);
  }
}

void Simulator::run_until(double t, const std::function<void(const Simulator&)>& progress) {
  const long last = std::lround(t / sc_.dt);
  while (w_.step < last) {
    step();
    if (progress && w_.step % 1000 == 0) progress(*this);
  }
}

RunSummary Simulator::summary() const {
  RunSummary s;
  s.sim_time_s = w_.time;
  double dist = 0.0;
  double active_time = 0.0;
  for (const VehicleRuntime& r : w_.vehicles) {
    dist += r.active_distance;
    active_time += r.active_time;
    s.missions_completed += r.missions;
    s.plans += r.plans;
    s.failed_plans += r.failed_plans;
  }
  const int n = static_cast<int>(w_.vehicles.size());
  if (w_.time > 0 && n > 0) {
    s.avg_speed = active_time > 0 ? dist / active_time : 0.0;  // over working vehicles only
    s.throughput = s.missions_completed / w_.time;
  }
  const long calls = s.plans + s.failed_plans;
  s.plan_time_mean_us = calls ? plan_time_total_us_ / calls : 0.0;
  s.plan_time_max_us = plan_time_max_us_;
  s.safety = safety_;
  s.faults_injected = w_.faults_injected;
  s.stall_events = static_cast<long>(w_.stalls.size());
  for (const StallEvent& e : w_.stalls) s.stalls_open += e.cleared_s < 0 ? 1 : 0;
  return s;
}

}  // namespace hw
