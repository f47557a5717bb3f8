#include "src/sim/faults.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "src/sim/stall_detector.hpp"

namespace hw {
namespace {

constexpr double kTimeEps = 1e-9;  // slack when comparing event times with the clock, s
constexpr double kNever = std::numeric_limits<double>::infinity();

// `at: random`: the failure moment of a cycle starting now, uniform over N mission times.
void draw_cycle_failure(const FaultsDef& f, WorldState& w, int v) {
  VehicleRuntime& r = w.vehicles[v];
  r.cycle_start_missions = r.missions;
  r.cycle_fail_at = w.time + w.fault_rng.uniform() * f.every_missions * f.every_duration;
}

}  // namespace

void fail_vehicle(const SimModel& m, WorldState& w, int v, double duration) {
  VehicleRuntime& r = w.vehicles[v];
  if (!r.active) return;
  r.active = false;
  r.inactive_until = w.time + duration;
  ++r.failures;
  ++w.faults_injected;
  if (m.sc.faults.visibility == FailureVisibility::Silent) w.hub.set_silent_since(v, w.time);
}

void start_faults(const SimModel& m, WorldState& w) {
  const FaultsDef& f = m.sc.faults;
  if (f.every_missions <= 0 || !f.every_random) return;
  for (int v = 0; v < m.sc.vehicle_count; ++v) draw_cycle_failure(f, w, v);
}

void update_faults(const SimModel& m, WorldState& w) {
  const FaultsDef& f = m.sc.faults;
  if (!f.any()) return;
  const double period = m.sc.hub_period;
  for (const FailureDef& d : f.failures) {
    // Scheduled failures fire in the round that contains their time.
    if (d.at <= w.time + kTimeEps && d.at > w.time - period + kTimeEps) fail_vehicle(m, w, d.vehicle, d.duration);
  }
  const double p = f.random_rate * period;  // probability of a failure per vehicle in one round
  for (int v = 0; v < m.sc.vehicle_count; ++v) {
    VehicleRuntime& r = w.vehicles[v];
    if (!r.active && w.time >= r.inactive_until - kTimeEps) {
      r.active = true;  // back: it resumes its leg from where it stopped, and talks to the hub again
      r.still_since = w.time;
      w.hub.set_silent_since(v, kNever);
      note_progress(m, w, v);
    }
    if (p > 0 && r.active && w.fault_rng.uniform() < p) fail_vehicle(m, w, v, f.random_duration);
    if (r.active && w.time >= r.cycle_fail_at - kTimeEps) {  // `inactive_every.at: random`: this cycle's failure
      r.cycle_fail_at = kNever;
      fail_vehicle(m, w, v, f.every_duration);
    }
  }
}

void update_rogues(const SimModel& m, WorldState& w) {
  const std::vector<RogueDef>& list = m.sc.faults.rogue;
  if (list.empty()) return;
  if (w.rogue.empty()) w.rogue.assign(m.sc.vehicle_count, RogueState{});
  for (const RogueDef& d : list) {
    RogueState& rs = w.rogue[d.vehicle];
    if (rs.kind != RogueKind::None || w.time < d.at - kTimeEps) continue;
    rs.kind = d.kind;
    ++w.faults_injected;
    if (d.kind == RogueKind::NoBrakes) rs.brake_fraction = d.brake_fraction;
    if (d.kind == RogueKind::StuckThrottle) {
      // The throttle sticks driving the way the vehicle goes: its speed's sign, else its leg's direction, else +.
      const VehicleState& s = w.states[d.vehicle];
      const VehicleRuntime& r = w.vehicles[d.vehicle];
      rs.throttle_axis = orient_of(s.theta);
      rs.throttle_sign = 1;
      if (s.v != 0.0) {
        rs.throttle_sign = s.v > 0.0 ? 1 : -1;
      } else if (r.mode == Mode::Moving) {
        const Dir dir = move_dir(r.traj.steps[r.k].d);
        rs.throttle_sign = (dir == Dir::E || dir == Dir::N) ? 1 : -1;
      }
    }
  }
}

void fail_after_mission_if_due(const SimModel& m, WorldState& w, int v) {
  const FaultsDef& f = m.sc.faults;
  const int every = f.every_missions;
  if (every <= 0) return;
  VehicleRuntime& r = w.vehicles[v];
  if (!f.every_random) {
    if (r.missions % every == 0) fail_vehicle(m, w, v, f.every_duration);
    return;
  }
  if (r.missions - r.cycle_start_missions < every) return;
  // The cycle is over: its failure comes now if its moment has not come yet (a cycle that ran faster than N mission
  // times), then the next cycle starts.
  if (!std::isinf(r.cycle_fail_at)) fail_vehicle(m, w, v, f.every_duration);
  draw_cycle_failure(f, w, v);
}

void process_due_requests(WorldState& w) {
  if (w.pending.empty()) return;
  std::size_t keep = 0;
  for (std::size_t k = 0; k < w.pending.size(); ++k) {
    if (w.pending[k].due_round <= w.round) {
      w.hub.request(w.pending[k].vehicle, w.pending[k].cells);
    } else {
      if (keep != k) w.pending[keep] = std::move(w.pending[k]);  // (a self-move would empty the cells)
      ++keep;
    }
  }
  w.pending.resize(keep);
}

void send_request(const SimModel& m, WorldState& w, int v, std::span<const int> cells) {
  const int delay = m.sc.faults.hub_delay_rounds;
  if (delay > 0) {
    w.pending.push_back({w.round + delay, v, {cells.begin(), cells.end()}});
    ++w.faults_injected;
  } else {
    w.hub.request(v, cells);
  }
}

bool grant_reply_lost(const SimModel& m, WorldState& w) {
  const double p = m.sc.faults.lost_grant;
  if (p > 0 && w.fault_rng.uniform() < p) {
    ++w.faults_injected;
    return true;
  }
  return false;
}

bool release_lost(const SimModel& m, WorldState& w) {
  const double p = m.sc.faults.lost_release;
  if (p > 0 && w.fault_rng.uniform() < p) {
    ++w.faults_injected;
    return true;
  }
  return false;
}

}  // namespace hw
