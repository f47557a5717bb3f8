#pragma once
/// \file Fault injection settings of a scenario (`faults:`): vehicle failures, a late hub, lost messages.
#include <limits>
#include <vector>

namespace hw {

/// One scheduled failure of one vehicle.
struct FailureDef {
  int vehicle = 0;         ///< which vehicle
  double at = 0.0;         ///< when it fails, s
  double duration = 0.0;   ///< how long it stays inactive, s (infinity = permanently)
};

/// All injected faults; the defaults inject nothing.
struct FaultsDef {
  std::vector<FailureDef> failures;   ///< `faults.failures`: scheduled failures
  double random_rate = 0.0;           ///< `faults.random_failures.rate`: failures per vehicle per second
  double random_duration = 10.0;      ///< `faults.random_failures.duration`: s (infinity = permanent)
  int every_missions = 0;             ///< `faults.inactive_every.missions`: inactive after every N-th mission (0 = off)
  double every_duration = 10.0;       ///< `faults.inactive_every.duration`: s
  int hub_delay_rounds = 0;           ///< `faults.hub_delay_rounds`: grants answered this many hub rounds late
  double lost_grant = 0.0;            ///< `faults.lost_grant`: probability that a grant reply is lost
  double lost_release = 0.0;          ///< `faults.lost_release`: probability that a release message is lost
  /// True when any fault is configured.
  bool any() const {
    return !failures.empty() || random_rate > 0 || every_missions > 0 || hub_delay_rounds > 0 || lost_grant > 0 ||
           lost_release > 0;
  }
};

/// Settings of the run monitor (`monitor:`).
struct MonitorDef {
  double stall_after = 30.0;      ///< `monitor.stall_after`: a vehicle that has not got closer to its target for this long is stalled, s
  double timeline_period = 10.0;  ///< `monitor.timeline_period`: spacing of the run JSON's timeline samples, s
};

}  // namespace hw
