#include "src/sim/state_hash.hpp"

#include <span>

#include "src/core/state_hasher.hpp"

namespace hw {
namespace {

void add_state(StateHasher& h, const VehicleState& s) {
  for (double d : {s.x, s.y, s.theta, s.v, s.omega}) h.add(d);
}

void add_cell(StateHasher& h, Cell c) {
  h.add(c.i);
  h.add(c.j);
}

void add_trajectory(StateHasher& h, const Trajectory& tr) {
  h.add(static_cast<std::uint64_t>(tr.steps.size()));
  for (const TrajStep& s : tr.steps) {
    add_cell(h, s.s.cell);
    h.add(s.s.r);
    h.add(s.t);
    h.add(s.d);
    h.add(s.wait);
  }
}

void add_runtime(StateHasher& h, const VehicleRuntime& r) {
  add_trajectory(h, r.traj);
  h.add(static_cast<std::uint64_t>(r.k));
  h.add(static_cast<std::uint64_t>(r.leg_end));
  h.add(r.mode);
  h.add_all(std::span<const int>(r.leg));
  h.add(r.aim);
  h.add(r.wait_until);
  h.add(r.rotate_to);
  add_cell(h, r.target);
  h.add(r.has_target);
  h.add(static_cast<std::uint64_t>(r.next_target));
  h.add(r.next_plan_at);
  h.add(r.still_since);
  h.add(r.odometer);
  h.add(r.missions);
  h.add(r.plans);
  h.add(r.failed_plans);
  h.add(r.last_arrival);
  h.add(r.active);
  h.add(r.inactive_until);
  h.add(r.failures);
  h.add(r.cycle_start_missions);
  h.add(r.cycle_fail_at);
  h.add(r.active_time);
  h.add(r.active_distance);
  h.add(r.best_distance);
  h.add(r.last_progress);
  h.add(r.stall_event);
  h.add(r.mission_since);
  h.add(r.progress_cell);
  h.add(r.priority_planned);
  h.add(r.yield_after);
  h.add(static_cast<std::uint64_t>(r.push_plans));
  h.add(r.release_wait_of);
  h.add(r.release_best);
  h.add(r.release_since);
  h.add(r.driving_back);
  h.add(r.group_seeded_at);
}

// The space-time index in its stored order: a cell lists its stays in publish order, which depends on the history
// of publishes rather than on the published trajectories alone, and AHA and WHCA read the stays in that order.
void add_index(StateHasher& h, const SpaceTimeIndex& index, int cells) {
  for (int c = 0; c < cells; ++c) {
    const auto stays = index.stays(c);
    h.add(static_cast<std::uint64_t>(stays.size()));
    for (const StayInterval& s : stays) {
      h.add(s.vehicle);
      h.add(s.t_in);
      h.add(s.t_out);
      h.add(s.d);
      add_cell(h, s.s.cell);
      h.add(s.s.r);
    }
  }
}

void add_hub(StateHasher& h, const Hub& hub) {
  const int n = hub.vehicles();
  for (int v = 0; v < n; ++v) {
    h.add_all(hub.reserved(v));
    add_trajectory(h, hub.trajectory(v));
    h.add(hub.silent_since(v));
  }
  const int cells = hub.grid().cells();
  add_index(h, hub.index(), cells);
  for (int c = 0; c < cells; ++c) h.add(hub.occupant(c));
  h.add_all(hub.congestion());
  h.add(hub.now());
  h.add(hub.version());
}

}  // namespace

std::uint64_t state_hash(const WorldState& w, const Dynamics& dyn) {
  StateHasher h;
  h.add(w.time);
  h.add(w.step);
  h.add(w.round);
  h.add(static_cast<std::uint64_t>(w.states.size()));
  for (std::size_t v = 0; v < w.states.size(); ++v) {
    add_state(h, w.states[v]);
    add_runtime(h, w.vehicles[v]);
  }
  add_hub(h, w.hub);
  for (std::size_t off : w.pub_offset) h.add(static_cast<std::uint64_t>(off));
  h.add(static_cast<std::uint64_t>(w.pending.size()));
  for (const PendingRequest& p : w.pending) {
    h.add(p.due_round);
    h.add(p.vehicle);
    h.add_all(std::span<const int>(p.cells));
  }
  h.add(w.rng.state());
  h.add(w.fault_rng.state());
  const SafetyCounts& s = w.safety;
  for (long c : {s.reservation_overlaps, s.footprint_outside, s.cannot_stop, s.vehicle_contacts, s.obstacle_contacts})
    h.add(c);
  h.add(static_cast<std::uint64_t>(w.stalls.size()));
  for (const StallEvent& e : w.stalls) {
    h.add(e.detected_s);
    h.add(e.cleared_s);
    h.add_all(std::span<const int>(e.vehicles));
    for (Cell c : e.cells) add_cell(h, c);
    h.add(e.open);
  }
  h.add(w.no_progress_max_s);
  h.add(w.no_progress_max_vehicle);
  h.add(w.no_progress_max_at_s);
  h.add(w.mission_time_max_s);
  h.add(w.mission_time_max_vehicle);
  h.add(w.mission_time_max_at_s);
  h.add(static_cast<std::uint64_t>(w.timeline.size()));
  for (const TimelinePoint& p : w.timeline) {
    h.add(p.t);
    h.add(p.missions);
    h.add(p.distance);
    h.add(p.active);
    h.add(p.violations);
  }
  h.add(w.faults_injected);
  if (!w.rogue.empty()) {  // only with `faults.rogue` (runs without it hash exactly as before it existed)
    for (const RogueState& r : w.rogue) {
      h.add(r.kind);
      h.add(r.brake_fraction);
      h.add(r.throttle_axis);
      h.add(r.throttle_sign);
    }
  }
  dyn.hash_state(h);
  return h.value();
}

std::uint64_t state_hash(const Simulator& sim) { return state_hash(sim.world(), sim.dynamics()); }

}  // namespace hw
