#include "src/sim/faults.hpp"

#include <utility>

#include "src/sim/stall_detector.hpp"

namespace hw {
namespace {

constexpr double kTimeEps = 1e-9;  // slack when comparing event times with the clock, s

}  // namespace

void fail_vehicle(WorldState& w, int v, double duration) {
  VehicleRuntime& r = w.vehicles[v];
  if (!r.active) return;
  r.active = false;
  r.inactive_until = w.time + duration;
  ++r.failures;
  ++w.faults_injected;
}

void update_faults(const SimModel& m, WorldState& w) {
  const FaultsDef& f = m.sc.faults;
  if (!f.any()) return;
  const double period = m.sc.hub_period;
  for (const FailureDef& d : f.failures) {
    // Scheduled failures fire in the round that contains their time.
    if (d.at <= w.time + kTimeEps && d.at > w.time - period + kTimeEps) fail_vehicle(w, d.vehicle, d.duration);
  }
  const double p = f.random_rate * period;  // probability of a failure per vehicle in one round
  for (int v = 0; v < m.sc.vehicle_count; ++v) {
    VehicleRuntime& r = w.vehicles[v];
    if (!r.active && w.time >= r.inactive_until - kTimeEps) {
      r.active = true;  // back: it resumes its leg from where it stopped
      r.still_since = w.time;
      note_progress(m, w, v);
    }
    if (p > 0 && r.active && w.fault_rng.uniform() < p) fail_vehicle(w, v, f.random_duration);
  }
}

void fail_after_mission_if_due(const SimModel& m, WorldState& w, int v) {
  const int every = m.sc.faults.every_missions;
  if (every > 0 && w.vehicles[v].missions % every == 0) fail_vehicle(w, v, m.sc.faults.every_duration);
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
