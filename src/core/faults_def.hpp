#pragma once
/// \file Fault injection settings of a scenario (`faults:`): vehicle failures, a late hub, lost messages, rogue
/// vehicles.
#include <cstdint>
#include <limits>
#include <vector>

namespace hw {

/// One scheduled failure of one vehicle.
struct FailureDef {
  int vehicle = 0;         ///< which vehicle
  double at = 0.0;         ///< when it fails, s
  double duration = 0.0;   ///< how long it stays inactive, s (infinity = permanently)
};

/// How a rogue vehicle breaks the protocol (`faults.rogue[].kind`).
enum class RogueKind : std::uint8_t {
  None,                 ///< not rogue (yet)
  NoBrakes,             ///< `no_brakes`: decelerates at most brake_fraction * u-bar, so it overruns its reservation
  IgnoresReservations,  ///< `ignores_reservations`: drives each leg to its break point without waiting for grants
  StuckThrottle,        ///< `stuck_throttle`: full throttle along its axis of travel up to v-bar, never brakes or turns
};

/// Default `faults.rogue[].brake_fraction` of a no_brakes vehicle: fraction of u-bar left for braking.
inline constexpr double kDefaultBrakeFraction = 0.25;

/// One rogue vehicle: from `at` on it ignores part of the protocol (the hub's guarantee does not cover it).
struct RogueDef {
  int vehicle = 0;                             ///< which vehicle
  double at = 0.0;                             ///< when it turns rogue, s
  RogueKind kind = RogueKind::NoBrakes;        ///< what it ignores
  double brake_fraction = kDefaultBrakeFraction;  ///< no_brakes: deceleration limit as a fraction of u-bar, in [0, 1)
};

/// What the hub, and so the planners, still get from a failed vehicle (`faults.visibility`).
enum class FailureVisibility : std::uint8_t {
  Silent,   ///< it sends nothing: its reservations and last published trajectory stay exactly as published (paper)
  Visible,  ///< it is still heard: its held-up trajectory is re-timed from now and its final rest re-anchored at now
};

/// All injected faults; the defaults inject nothing.
struct FaultsDef {
  std::vector<FailureDef> failures;   ///< `faults.failures`: scheduled failures
  double random_rate = 0.0;           ///< `faults.random_failures.rate`: failures per vehicle per second
  double random_duration = 10.0;      ///< `faults.random_failures.duration`: s (infinity = permanent)
  int every_missions = 0;             ///< `faults.inactive_every.missions`: inactive after every N-th mission (0 = off)
  double every_duration = 10.0;       ///< `faults.inactive_every.duration`: s
  bool every_random = false;          ///< `faults.inactive_every.at: random`: once per N-mission cycle, at a moment drawn
                                      ///< uniformly over N * duration s from the cycle's start (`after`: at its end)
  FailureVisibility visibility = FailureVisibility::Silent;  ///< `faults.visibility`: silent (default) or visible
  int hub_delay_rounds = 0;           ///< `faults.hub_delay_rounds`: grants answered this many hub rounds late
  double lost_grant = 0.0;            ///< `faults.lost_grant`: probability that a grant reply is lost
  double lost_release = 0.0;          ///< `faults.lost_release`: probability that a release message is lost
  std::vector<RogueDef> rogue;        ///< `faults.rogue`: vehicles that break the protocol
  /// True when any fault is configured.
  bool any() const {
    return !failures.empty() || random_rate > 0 || every_missions > 0 || hub_delay_rounds > 0 || lost_grant > 0 ||
           lost_release > 0 || !rogue.empty();
  }
};

/// Settings of the run monitor (`monitor:`).
struct MonitorDef {
  double stall_after = 30.0;      ///< `monitor.stall_after`: a vehicle that has not got closer to its target for this long is stalled, s
  double timeline_period = 10.0;  ///< `monitor.timeline_period`: spacing of the run JSON's timeline samples, s
  bool margin = false;            ///< `monitor.margin`: measure safety.min_margin_cells (off: it costs ~15 % of a run)
};

}  // namespace hw
