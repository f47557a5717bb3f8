#include "src/core/scenario_sections.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace hw {
namespace {

constexpr double kMaxDt = 0.1;               // longest physics step, s (the messages say "0.1 s")
constexpr double kStepMultipleTol = 1e-6;    // hub.period / physics.dt this close to a whole number is one
constexpr double kMaxDuration = 1e7;         // longest simulated time, s (the message says "1e7 s")
constexpr double kMinTimelinePeriod = 0.1;   // shortest spacing of timeline samples, s (the message says "0.1 s")
constexpr long kMaxSeed = 9007199254740991L; // 2^53 - 1: the largest seed a double (YAML number) holds exactly

/// True for the YAML spellings of infinity accepted by `limits.accel`.
bool is_infinity(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  const std::string& v = n.Scalar();
  return v == "inf" || v == "+inf" || v == ".inf" || v == "+.inf" || v == ".Inf" || v == ".INF" || v == "Inf" ||
         v == "infinity" || v == "Infinity";
}

}  // namespace

void parse_limits(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node lim = root["limits"];
  if (!lim) return;
  rd.require_map(lim, "limits");
  rd.check_keys(lim, {"v_max", "u_max", "omega_max", "alpha_max", "accel"}, "'limits'");
  if (lim["accel"]) {
    if (!is_infinity(lim["accel"])) {
      rd.fail(lim["accel"], "'limits.accel' only takes 'inf' (unit-time mode); set finite limits with u_max and alpha_max");
    }
    if (lim["u_max"] || lim["alpha_max"]) {
      rd.fail(lim["accel"], "'limits.accel: inf' cannot be combined with 'u_max' or 'alpha_max'");
    }
    sc.limits.unit_time = true;
    sc.limits.u_max = std::numeric_limits<double>::infinity();
    sc.limits.alpha_max = std::numeric_limits<double>::infinity();
  }
  if (lim["v_max"]) sc.limits.v_max = rd.positive(lim["v_max"], "limits.v_max");
  if (lim["u_max"]) sc.limits.u_max = rd.positive(lim["u_max"], "limits.u_max");
  if (lim["omega_max"]) sc.limits.omega_max = rd.positive(lim["omega_max"], "limits.omega_max");
  if (lim["alpha_max"]) sc.limits.alpha_max = rd.positive(lim["alpha_max"], "limits.alpha_max");
}

void parse_hub(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node hub = root["hub"];
  if (!hub) return;
  rd.require_map(hub, "hub");
  rd.check_keys(hub, {"period"}, "'hub'");
  if (hub["period"]) sc.hub_period = rd.positive(hub["period"], "hub.period");
}

void parse_physics(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  if (const YAML::Node ph = root["physics"]) {
    rd.require_map(ph, "physics");
    if (ph["dt"]) sc.dt = rd.positive(ph["dt"], "physics.dt");
    sc.physics.file = rd.file();
    rd.params(ph, "", sc.physics, {"dt"}, true);
  }
  if (sc.dt > kMaxDt) rd.fail(root["physics"]["dt"], "'physics.dt' must be at most 0.1 s");
  const double ratio = sc.hub_period / sc.dt;
  if (std::abs(ratio - std::round(ratio)) > kStepMultipleTol || std::round(ratio) < 1) {
    const YAML::Node where = root["hub"] ? root["hub"] : root;
    rd.fail(where, "'hub.period' must be a whole multiple of 'physics.dt'");
  }
}

void parse_dynamics(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node dn = root["dynamics"];
  if (!dn) return;
  sc.dynamics = rd.string(dn, "dynamics");
  sc.dynamics_line = rd.line(dn);
  sc.dynamics_col = rd.col(dn);
}

void parse_planner(const YamlReader& rd, YAML::Node root, const PlannerCatalog& planners, Scenario& sc) {
  const YAML::Node pl = root["planner"];
  if (!pl) return;
  sc.planner.common.file = rd.file();
  if (pl.IsScalar()) {
    sc.planner.name = pl.Scalar();
    sc.planner.line = rd.line(pl);
    sc.planner.col = rd.col(pl);
    return;
  }
  rd.require_map(pl, "planner");
  if (!pl["name"]) rd.fail(pl, "missing required key 'planner.name'");
  sc.planner.name = rd.string(pl["name"], "planner.name");
  sc.planner.line = rd.line(pl["name"]);
  sc.planner.col = rd.col(pl["name"]);
  // Sub-maps named after a planner are per-planner blocks; everything else is common.
  std::set<std::string> skip = {"name"};
  for (auto it = pl.begin(); it != pl.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (planners.find(k)) {
      skip.insert(k);
      rd.require_map(it->second, "planner." + k);
      ParamSet block;
      block.file = rd.file();
      rd.params(it->second, "", block, {});
      sc.planner.blocks[k] = block;
    }
  }
  rd.params(pl, "", sc.planner.common, skip);
}

void parse_run(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  if (root["seed"]) sc.seed = static_cast<std::uint64_t>(rd.integer(root["seed"], "seed", 0, kMaxSeed));
  if (root["duration"]) {
    sc.duration = rd.positive(root["duration"], "duration");
    if (sc.duration > kMaxDuration) rd.fail(root["duration"], "'duration' is absurdly long (more than 1e7 s)");
  }
  if (root["warmup"]) {
    sc.warmup = rd.number(root["warmup"], "warmup");
    if (sc.warmup < 0 || sc.warmup >= sc.duration)
      rd.fail(root["warmup"], "'warmup' must be in [0, duration) s (duration is " + std::to_string(sc.duration) + " s)");
  }
}

void parse_monitor(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node mo = root["monitor"];
  if (!mo) return;
  rd.require_map(mo, "monitor");
  rd.check_keys(mo, {"stall_after", "timeline_period", "margin"}, "'monitor'");
  if (mo["margin"]) sc.monitor.margin = rd.boolean(mo["margin"], "monitor.margin");
  if (mo["stall_after"]) sc.monitor.stall_after = rd.positive(mo["stall_after"], "monitor.stall_after");
  if (mo["timeline_period"]) {
    sc.monitor.timeline_period = rd.positive(mo["timeline_period"], "monitor.timeline_period");
    if (sc.monitor.timeline_period < kMinTimelinePeriod) rd.fail(mo["timeline_period"], "'monitor.timeline_period' must be at least 0.1 s");
  }
}

void parse_outputs(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node out = root["outputs"];
  if (!out) return;
  rd.require_map(out, "outputs");
  rd.check_keys(out, {"json"}, "'outputs'");
  if (out["json"]) sc.json_out = rd.string(out["json"], "outputs.json");
}

}  // namespace hw
