#pragma once
/// \file Fault injection (`faults:`): failed vehicles stop inside their reservation and fall silent; a late hub
/// answers requests some rounds late; grant replies and release messages get lost; rogue vehicles break the
/// protocol (weak brakes, no waiting for grants, a stuck throttle). Every draw uses `w.fault_rng`.
#include <span>

#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// Fails vehicle v for `duration` s (infinity: for good), unless it is failed already. Under silent failures
/// (`faults.visibility`) the hub stops hearing from it (Hub::silent_since).
void fail_vehicle(const SimModel& m, WorldState& w, int v, double duration);

/// Time 0: draws each vehicle's first failure moment under `faults.inactive_every.at: random`.
void start_faults(const SimModel& m, WorldState& w);

/// Start of a hub round: fires scheduled failures due in this round, brings back vehicles whose failure is over
/// and draws random failures (`faults.random_failures`).
void update_faults(const SimModel& m, WorldState& w);

/// `faults.inactive_every`: call when vehicle v completed a mission. With `at: after`, fails it after every N-th
/// mission; with `at: random`, ends its N-mission cycle (failing it now if the cycle's failure has not come yet) and
/// draws the next cycle's failure moment.
void fail_after_mission_if_due(const SimModel& m, WorldState& w, int v);

/// The late hub answers, in arrival order, every pending request whose delay is over.
void process_due_requests(WorldState& w);

/// Vehicle v asks the hub for `cells`: granted now, or queued for `faults.hub_delay_rounds` rounds.
void send_request(const SimModel& m, WorldState& w, int v, std::span<const int> cells);

/// True when the reply to a request just sent is lost (`faults.lost_grant`): the vehicle does not learn of it.
bool grant_reply_lost(const SimModel& m, WorldState& w);

/// True when a release message is lost (`faults.lost_release`): the hub keeps the cells until the next round.
bool release_lost(const SimModel& m, WorldState& w);

/// Every physics step, before the controllers: turns the vehicles listed in `faults.rogue` rogue once the clock
/// reaches their `at` (sizes `w.rogue` on the first call; nothing when no rogue is configured).
void update_rogues(const SimModel& m, WorldState& w);

/// The rogue kind of vehicle v now (RogueKind::None when it is not rogue).
inline RogueKind rogue_kind(const WorldState& w, int v) {
  return w.rogue.empty() ? RogueKind::None : w.rogue[v].kind;
}

}  // namespace hw
