#include "src/sim/simulator.hpp"

#include <algorithm>
#include <cmath>

#include "src/core/cpu_clock.hpp"
#include "src/sim/executive.hpp"
#include "src/sim/faults.hpp"
#include "src/sim/missions.hpp"
#include "src/sim/stall_detector.hpp"

namespace hw {
namespace {

constexpr std::uint64_t kFaultStreamSalt = 0x5EED0FFA17ull;  // fault_rng seed = scenario seed ^ this
constexpr long kProgressEverySteps = 1000;                  // run_until calls `progress` this often, steps
constexpr int kMinVehiclesPerThread = 128;  // per-vehicle work of fewer vehicles per thread stays on one thread

}  // namespace

Simulator::Simulator(const Scenario& scenario, std::unique_ptr<Planner> planner, PlannerOptions options,
                     std::unique_ptr<Dynamics> dynamics)
    : sc_(scenario),
      grid_(scenario.make_grid()),
      opt_(options),
      planner_(std::move(planner)),
      dyn_(std::move(dynamics)),
      model_{sc_, grid_, opt_, dyn_->arrive_tol(), dyn_->rest_tol()},
      w_(grid_, scenario.vehicle_count),
      monitor_(grid_, scenario.footprint, scenario.limits, scenario.vehicle_count) {
  round_steps_ = std::max(1L, std::lround(sc_.hub_period / sc_.dt));
  monitor_.set_margin(sc_.monitor.margin);
  w_.rng = Rng(sc_.seed);
  w_.fault_rng = Rng(sc_.seed ^ kFaultStreamSalt);
  const int n = sc_.vehicle_count;
  goals_.resize(n);
  occupant_cells_.assign(n, -1);
  place_vehicles(model_, w_);
  start_faults(model_, w_);
  for (int v = 0; v < n; ++v) {
    const VehicleState& s = w_.states[v];
    const int c = grid_.index(grid_.cell_at(s.x, s.y));
    w_.hub.request(v, std::span<const int>(&c, 1));
    draw_target(model_, w_, v);
    note_progress(model_, w_, v);
  }
  dyn_->reset(w_.states);
}

// Hub round: faults, congestion, planners and reservations (each in the hub's fixed order), stall detector.
void Simulator::hub_round() {
  w_.hub.set_now(w_.time);
  for (int v = 0; v < sc_.vehicle_count; ++v) {
    const VehicleState& s = w_.states[v];
    occupant_cells_[v] = grid_.index(grid_.cell_at(s.x, s.y));
  }
  w_.hub.set_occupants(occupant_cells_);
  update_faults(model_, w_);
  // Planning phase: congestion levels, fresh estimates of held-up vehicles, then the vehicles that plan.
  if (opt_.congestion) congestion_.update(model_, w_, occupant_cells_);
  // wants_plan in the same pass (the vehicle's runtime line is loaded once): neither refresh_estimate nor the stall
  // priority's update nor end_at_next_stop below changes what it reads (mode, active, target, clocks, speed).
  wants_.resize(sc_.vehicle_count);
  for (int v = 0; v < sc_.vehicle_count; ++v) {
    refresh_estimate(model_, w_, v);
    wants_[v] = wants_plan(model_, w_, v) ? 1 : 0;
  }
  // Stall priority: the priority vehicles plan first (highest first), when they want to or have not planned with
  // priority yet; one that cannot plan now stops at its next stop and plans there.
  const bool prio = opt_.priority_after > 0.0;
  if (prio) priority_.update(model_, w_, opt_.priority_after);
  planning_.clear();
  if (prio) {
    for (int v : priority_.order()) {
      if (wants_[v] != 0 || (!w_.vehicles[v].priority_planned && can_plan_now(w_, v))) {
        planning_.push_back(v);
      } else if (!w_.vehicles[v].priority_planned) {
        end_at_next_stop(w_, v);
      }
    }
  }
  for (int v = 0; v < sc_.vehicle_count; ++v)
    if ((!prio || priority_.rank(v) < 0) && wants_[v] != 0) planning_.push_back(v);
  // Iterative planning (paper Sec. 6): vehicles planning in the same round first plan and publish with the
  // conflict costs scaled down, then again with the costs raised a step each round; the last round is binding.
  const int rounds = planning_.size() >= 2 ? opt_.iterative_rounds : 1;
  const double step = opt_.iterative_step > 0.0 ? opt_.iterative_step : (rounds > 1 ? 1.0 / (rounds - 1) : 1.0);
  for (int k = 0; k + 1 < rounds; ++k)
    for (int v : planning_) plan(v, std::min(1.0, k * step), false);
  // A vehicle reserves right after it has planned (paper Sec. 4.2: "The vehicles proceed to reserving space
  // immediately after planning"), so the next planner in the order sees its new reservation. Reserving twice in a
  // round is harmless: the second call asks for the same cells.
  for (int v : planning_) {
    plan(v, 1.0, true);
    reservations_.reserve(model_, w_, v);
    reservations_.claim_after_turn(model_, w_, v);
  }
  if (prio && !priority_.order().empty()) yield_to_priority();
  if (opt_.group_replan && w_.round % kStallCheckRounds == 0) replan_groups();
  // Reservation phase: the late hub's answers, then every active vehicle in order.
  process_due_requests(w_);
  for (int v = 0; v < sc_.vehicle_count; ++v)
    if (w_.vehicles[v].active) reservations_.reserve(model_, w_, v);
  if (w_.round % kStallCheckRounds == 0) update_stalls(model_, w_);
  ++w_.round;
}

// Stall priority: every vehicle whose published trajectory meets a priority vehicle's re-plans now with the priority
// vehicles as hard constraints (at most kMaxYieldPlans a round, each at most once per t-hat); one that cannot plan
// now stops at its next stop and re-plans there.
void Simulator::yield_to_priority() {
  priority_.record_paths(model_, w_);
  priority_.find_yielders(model_, w_, yielders_);
  int planned = 0, pushes = 0;
  for (const Yielder& y : yielders_) {
    const int x = y.vehicle;
    VehicleRuntime& r = w_.vehicles[x];
    if (!r.active) continue;
    if (priority_.pushing(w_, x)) continue;  // carrying out a push: it keeps it (floors with obstacles)
    if (!can_plan_now(w_, x)) {
      // Its plan did not know of the priority vehicle: it stops at its next stop and plans there.
      if (w_.time >= r.yield_after && end_at_next_stop(w_, x)) r.yield_after = w_.time + opt_.replan_after;
      continue;
    }
    // On the priority vehicle's path: pushed off it, with the vehicles ahead of it on the push's route; otherwise a
    // plan around it.
    if (pushes < kMaxPushes && priority_.plan_push(model_, w_, x, y.to, chain_) &&
        pushes + static_cast<int>(chain_.size()) <= kMaxPushes) {
      for (Push& p : chain_) {
        const VehicleState& s = w_.states[p.vehicle];
        PlanResult pushed;
        pushed.trajectory = std::move(p.trajectory);
        pushed.found = true;
        adopt_plan(model_, w_, p.vehicle, std::move(pushed), {grid_.cell_at(s.x, s.y), orient_of(s.theta)});
        VehicleRuntime& rp = w_.vehicles[p.vehicle];
        if (grid_.has_obstacles()) {
          priority_.note_push(w_, p.vehicle);
        } else {
          rp.priority_planned = true;  // open grids: as before chains (note_push) were added
        }
        rp.yield_after = w_.time + opt_.replan_after;
        reservations_.reserve(model_, w_, p.vehicle);
        reservations_.claim_after_turn(model_, w_, p.vehicle);
        ++pushes;
      }
      continue;
    } else if (w_.time >= r.yield_after && planned < kMaxYieldPlans) {
      plan(x, 1.0, true);
      ++planned;
    } else {
      continue;
    }
    reservations_.reserve(model_, w_, x);
    reservations_.claim_after_turn(model_, w_, x);
  }
}

// Joint re-plans of stall groups: each group's plans are adopted, published and reserved together, as pushes are
// (no planner call; the search's CPU time counts as one plan() call per group searched).
void Simulator::replan_groups() {
  const double t0 = thread_cpu_s();
  const long searched = group_replan_.searched();
  group_replan_.plan_round(model_, w_, priority_, [this](const GroupPlan& p) {
    for (std::size_t i = 0; i < p.vehicles.size(); ++i) {
      const int v = p.vehicles[i];
      const VehicleState& s = w_.states[v];
      PlanResult res;
      res.trajectory = p.trajectories[i];
      res.found = true;
      adopt_plan(model_, w_, v, std::move(res), {grid_.cell_at(s.x, s.y), orient_of(s.theta)});
      priority_.note_push(w_, v);  // stall priority leaves it to carry out its part
      VehicleRuntime& r = w_.vehicles[v];
      if (priority_.rank(v) >= 0) r.priority_planned = true;
      r.yield_after = w_.time + opt_.replan_after;
    }
    for (int v : p.vehicles) {
      reservations_.reserve(model_, w_, v);
      reservations_.claim_after_turn(model_, w_, v);
    }
  });
  if (group_replan_.searched() == searched) return;
  const double us = 1e6 * (thread_cpu_s() - t0);
  w_.plan_time_total_us += us;
  w_.planner_calls += group_replan_.searched() - searched;
  w_.plan_time_max_us = std::max(w_.plan_time_max_us, us);
}

void Simulator::plan(int v, double cost_scale, bool commit) {
  const VehicleState& s = w_.states[v];
  PlanRequest req;
  req.vehicle = v;
  req.start = {grid_.cell_at(s.x, s.y), orient_of(s.theta)};
  req.goal = w_.vehicles[v].target;
  req.now = w_.time;
  req.state = s;
  req.limits = sc_.limits;
  req.cost_scale = cost_scale;
  if (opt_.priority_after > 0.0) {
    req.yield_to = priority_.yield_to(v);
    req.priority = priority_.rank(v) >= 0;
    if (commit && req.priority) w_.vehicles[v].priority_planned = true;
    if (commit && !req.yield_to.empty()) w_.vehicles[v].yield_after = w_.time + opt_.replan_after;
  }
  // CPU time of this thread, not wall time: on a shared machine wall time mostly measures the other processes.
  const double t0 = thread_cpu_s();
  PlanResult res = planner_->plan(req, w_.hub);
  const double us = 1e6 * (thread_cpu_s() - t0);
  w_.plan_time_total_us += us;
  ++w_.planner_calls;
  w_.plan_time_max_us = std::max(w_.plan_time_max_us, us);
  if (commit) {
    adopt_plan(model_, w_, v, std::move(res), req.start);
  } else {
    publish_draft(w_, v, std::move(res));
  }
}

void Simulator::step() {
  if (w_.step % round_steps_ == 0) hub_round();
  update_rogues(model_, w_);
  const int n = sc_.vehicle_count;
  std::string first;
  if (!pool_ && dyn_->steps_vehicles_independently()) {
    // One thread, a backend that steps each vehicle on its own: the per-vehicle passes (controllers, the state
    // before the step, the dynamics step, executors, the monitor's I2/I3) block by block of kStepBlock vehicles,
    // each block's runtimes, states, goals and monitor data still in cache from the pass before. Exactly the
    // separate passes: each pass reads and writes only its block's vehicles (and what no other pass reads, see
    // advance_executors), the monitor's cell map comes from the hub's lists, which no executor changes, and its
    // counts and descriptions are made in vehicle order after the last block.
    w_.time = static_cast<double>(++w_.step) * sc_.dt;  // the executors and the monitor see the new clock
    monitor_.begin_check(w_.hub, n, w_.time);
    for (int b = 0; b < n; b += kStepBlock) {
      const int e = std::min(n, b + kStepBlock);
      run_controllers(model_, w_, goals_, b, e);
      std::copy(w_.states.begin() + b, w_.states.begin() + e, block_before_.begin());
      dyn_->step_vehicles(goals_, sc_.dt, w_.states, static_cast<std::size_t>(b), static_cast<std::size_t>(e));
      const std::span<const VehicleState> before(block_before_.data(), static_cast<std::size_t>(e - b));
      advance_executors(model_, w_, before, b, e);
      monitor_.check_vehicles(w_.hub, w_.states, b, e);
    }
    first = monitor_.end_check(w_.hub, w_.states, w_.time, w_.safety);
  } else {
    step_passes();
    first = monitor_.check(w_.hub, w_.states, w_.time, w_.safety);
  }
  w_.safety.vehicle_contacts = dyn_->vehicle_contacts();
  w_.safety.obstacle_contacts = dyn_->obstacle_contacts();
  sample_timeline();  // after every count of this step is in
  if (strict_ && (!first.empty() || w_.safety.vehicle_contacts > 0 || w_.safety.obstacle_contacts > 0)) {
    throw SafetyAbort(first.empty() ? "vehicle contact in the physics backend at t=" + std::to_string(w_.time) + " s"
                                    : first);
  }
}

// The per-vehicle work of a step as one pass each over all vehicles (threads or a backend with one world), up to
// the safety check: controllers, the dynamics step, the clock, executors.
void Simulator::step_passes() {
  const int n = sc_.vehicle_count;
  if (pool_) {
    pool_->run(n, [this](int b, int e, int) { run_controllers(model_, w_, goals_, b, e); }, kMinVehiclesPerThread);
  } else {
    run_controllers(model_, w_, goals_);
  }
  before_ = w_.states;
  if (pool_ && dyn_->steps_vehicles_independently()) {
    pool_->run(
        n,
        [this](int b, int e, int) {
          dyn_->step_vehicles(goals_, sc_.dt, w_.states, static_cast<std::size_t>(b), static_cast<std::size_t>(e));
        },
        kMinVehiclesPerThread);
  } else {
    dyn_->step(goals_, sc_.dt, w_.states);
  }
  ++w_.step;
  w_.time = static_cast<double>(w_.step) * sc_.dt;
  advance_executors(model_, w_, before_);
}

void Simulator::set_threads(int threads) {
  monitor_.set_pool(nullptr);
  pool_.reset();
  if (threads > 1) {
    pool_ = std::make_unique<WorkerPool>(threads);
    monitor_.set_pool(pool_.get(), kMinVehiclesPerThread);
  }
}

void Simulator::sample_timeline() {
  const long every = std::max(1L, std::lround(sc_.monitor.timeline_period / sc_.dt));
  if (w_.step % every != 0) return;
  TimelinePoint p;
  p.t = w_.time;
  for (const VehicleRuntime& r : w_.vehicles) {
    p.missions += r.missions;
    p.distance += r.active_distance;
    p.active += r.active ? 1 : 0;
  }
  p.violations = w_.safety.total();
  w_.timeline.push_back(p);
}

void Simulator::run_until(double t, const std::function<void(const Simulator&)>& progress) {
  const long last = std::lround(t / sc_.dt);
  while (w_.step < last) {
    step();
    if (progress && w_.step % kProgressEverySteps == 0) progress(*this);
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
  // Per planner call: plans and failed_plans also count adopted stall-priority pushes, which call no planner.
  s.planner_calls = w_.planner_calls;
  s.plan_time_mean_us = s.planner_calls ? w_.plan_time_total_us / s.planner_calls : 0.0;
  s.plan_time_max_us = w_.plan_time_max_us;
  s.safety = w_.safety;
  s.min_margin_cells = monitor_.margin_on() ? monitor_.min_margin() : std::nan("");
  s.faults_injected = w_.faults_injected;
  s.stall_events = static_cast<long>(w_.stalls.size());
  for (const StallEvent& e : w_.stalls) s.stalls_open += e.cleared_s < 0 ? 1 : 0;
  s.stalls_open_standing = standing_stalls_open(model_, w_);
  s.no_progress_max_s = w_.no_progress_max_s;
  s.no_progress_max_vehicle = w_.no_progress_max_vehicle;
  s.no_progress_max_at_s = w_.no_progress_max_at_s;
  s.mission_time_max_s = w_.mission_time_max_s;
  s.mission_time_max_vehicle = w_.mission_time_max_vehicle;
  s.mission_time_max_at_s = w_.mission_time_max_at_s;
  return s;
}

}  // namespace hw
