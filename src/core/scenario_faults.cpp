#include "src/core/scenario_faults.hpp"

#include <string>

namespace hw {
namespace {

/// Reads `faults.rogue:` (a list of {vehicle, at, kind[, brake_fraction]}) into `sc.faults.rogue` (needs the
/// vehicle count and the limits parsed).
void parse_rogue(const YamlReader& rd, const YAML::Node& list, Scenario& sc) {
  FaultsDef& fd = sc.faults;
  if (!list.IsSequence()) rd.fail(list, "'faults.rogue' must be a list of {vehicle, at, kind}");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node e = list[k];
    const std::string name = "faults.rogue[" + std::to_string(k) + "]";
    rd.require_map(e, name);
    rd.check_keys(e, {"vehicle", "at", "kind", "brake_fraction"}, "'" + name + "'");
    if (!e["vehicle"] || !e["at"] || !e["kind"]) rd.fail(e, "'" + name + "' needs vehicle, at and kind");
    RogueDef d;
    d.vehicle = static_cast<int>(rd.integer(e["vehicle"], name + ".vehicle", 0, sc.vehicle_count - 1));  // rogue
    d.at = rd.number(e["at"], name + ".at");
    if (d.at < 0) rd.fail(e["at"], "'" + name + ".at' must not be negative");  // a rogue's at
    const std::string kind = rd.string(e["kind"], name + ".kind");
    if (kind == "no_brakes") {
      d.kind = RogueKind::NoBrakes;
      if (sc.limits.unit_time) {
        rd.fail(e["kind"], "'" + name + ".kind' no_brakes needs finite limits.accel (unit-time vehicles stop at once)");
      }
    } else if (kind == "ignores_reservations") {
      d.kind = RogueKind::IgnoresReservations;
    } else if (kind == "stuck_throttle") {
      d.kind = RogueKind::StuckThrottle;
    } else {
      rd.fail(e["kind"], "unknown rogue kind '" + kind + "' in '" + name +
                             ".kind' (known: ignores_reservations, no_brakes, stuck_throttle)");
    }
    if (e["brake_fraction"]) {
      if (d.kind != RogueKind::NoBrakes) {
        rd.fail(e["brake_fraction"], "'" + name + ".brake_fraction' is for kind no_brakes only");
      }
      d.brake_fraction = rd.number(e["brake_fraction"], name + ".brake_fraction");
      if (d.brake_fraction < 0 || d.brake_fraction >= 1) {
        rd.fail(e["brake_fraction"], "'" + name + ".brake_fraction' must be in [0, 1) (a fraction of limits.u_max)");
      }
    }
    for (const RogueDef& o : fd.rogue) {
      if (o.vehicle == d.vehicle) {
        rd.fail(e["vehicle"], "'" + name + ".vehicle': vehicle " + std::to_string(d.vehicle) + " is listed as rogue twice");
      }
    }
    fd.rogue.push_back(d);
  }
}

}  // namespace

void parse_faults(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node f = root["faults"];
  if (!f) return;
  rd.require_map(f, "faults");
  rd.check_keys(f, {"failures", "random_failures", "inactive_every", "hub_delay_rounds", "lost_grant", "lost_release",
                    "rogue", "visibility"},
                "'faults'");
  FaultsDef& fd = sc.faults;
  if (f["visibility"]) {
    const std::string vis = rd.string(f["visibility"], "faults.visibility");
    if (vis != "silent" && vis != "visible")
      rd.fail(f["visibility"], "'faults.visibility' = " + vis + " is not one of: silent, visible");
    fd.visibility = vis == "silent" ? FailureVisibility::Silent : FailureVisibility::Visible;
  }
  if (const YAML::Node list = f["failures"]) {
    if (!list.IsSequence()) rd.fail(list, "'faults.failures' must be a list of {vehicle, at, duration}");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const YAML::Node e = list[k];
      const std::string name = "faults.failures[" + std::to_string(k) + "]";
      rd.require_map(e, name);
      rd.check_keys(e, {"vehicle", "at", "duration"}, "'" + name + "'");
      if (!e["vehicle"] || !e["at"] || !e["duration"]) rd.fail(e, "'" + name + "' needs vehicle, at and duration");
      FailureDef d;
      d.vehicle = static_cast<int>(rd.integer(e["vehicle"], name + ".vehicle", 0, sc.vehicle_count - 1));
      d.at = rd.number(e["at"], name + ".at");
      if (d.at < 0) rd.fail(e["at"], "'" + name + ".at' must not be negative");
      d.duration = rd.number(e["duration"], name + ".duration", true);
      if (!(d.duration > 0)) rd.fail(e["duration"], "'" + name + ".duration' must be positive (.inf = permanent)");
      fd.failures.push_back(d);
    }
  }
  if (const YAML::Node rf = f["random_failures"]) {
    rd.require_map(rf, "faults.random_failures");
    rd.check_keys(rf, {"rate", "duration"}, "'faults.random_failures'");
    if (rf["rate"]) fd.random_rate = rd.number(rf["rate"], "faults.random_failures.rate");
    if (fd.random_rate < 0 || fd.random_rate > 10) rd.fail(rf["rate"], "'faults.random_failures.rate' must be in [0, 10] per s");
    if (rf["duration"]) fd.random_duration = rd.number(rf["duration"], "faults.random_failures.duration", true);
    if (!(fd.random_duration > 0)) rd.fail(rf["duration"], "'faults.random_failures.duration' must be positive");
  }
  if (const YAML::Node ie = f["inactive_every"]) {
    rd.require_map(ie, "faults.inactive_every");
    rd.check_keys(ie, {"missions", "duration", "at"}, "'faults.inactive_every'");
    if (ie["missions"]) fd.every_missions = static_cast<int>(rd.integer(ie["missions"], "faults.inactive_every.missions", 0, 1000000));
    if (ie["duration"]) fd.every_duration = rd.positive(ie["duration"], "faults.inactive_every.duration");
    if (ie["at"]) {
      const std::string at = rd.string(ie["at"], "faults.inactive_every.at");
      if (at != "after" && at != "random")
        rd.fail(ie["at"], "'faults.inactive_every.at' = " + at + " is not one of: after, random");
      fd.every_random = at == "random";
    }
  }
  if (const YAML::Node list = f["rogue"]) parse_rogue(rd, list, sc);
  if (f["hub_delay_rounds"]) fd.hub_delay_rounds = static_cast<int>(rd.integer(f["hub_delay_rounds"], "faults.hub_delay_rounds", 0, 1000));
  for (const char* key : {"lost_grant", "lost_release"}) {
    if (!f[key]) continue;
    const double p = rd.number(f[key], std::string("faults.") + key);
    if (p < 0 || p > 1) rd.fail(f[key], std::string("'faults.") + key + "' is a probability in [0, 1]");
    (std::string(key) == "lost_grant" ? fd.lost_grant : fd.lost_release) = p;
  }
}

}  // namespace hw
