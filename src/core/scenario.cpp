#include "src/core/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "src/core/input_error.hpp"

namespace hw {
namespace {

/// Reads typed values out of a YAML tree, reporting errors at the node's place in the file.
class Reader {
 public:
  Reader(std::string file, std::vector<YAML::Node> from_cli) : file_(std::move(file)), cli_(std::move(from_cli)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    const YAML::Mark m = n.Mark();
    if (from_cli(n)) throw InputError(file_ + " (--set)", 0, 0, msg);
    throw InputError(file_, m.line + 1, m.column + 1, msg);
  }

  bool from_cli(const YAML::Node& n) const {
    bool cli = n.Mark().line < 0;
    for (const YAML::Node& c : cli_) cli = cli || c.is(n);
    return cli;
  }

  void require_map(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, "'" + what + "' must be a map");
  }

  void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& where) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!known.count(k)) {
        std::string list;
        for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
        fail(it->first, "unknown key '" + k + "' in " + where + " (known: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& n, const std::string& key, bool allow_inf = false) const {
    if (!n.IsScalar()) fail(n, "'" + key + "' must be a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + key + "' must be a number, got '" + n.Scalar() + "'");
    }
    if (std::isnan(v) || (std::isinf(v) && !allow_inf)) fail(n, "'" + key + "' must be a finite number");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0)) fail(n, "'" + key + "' must be positive, got " + n.Scalar());
    return v;
  }

  long integer(const YAML::Node& n, const std::string& key, long lo, long hi) const {
    const double v = number(n, key);
    if (v != std::floor(v)) fail(n, "'" + key + "' must be an integer, got " + n.Scalar());
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
      fail(n, "'" + key + "' = " + n.Scalar() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<long>(v);
  }

  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, "'" + key + "' must be true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + key + "' must be true or false, got '" + n.Scalar() + "'");
    }
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, "'" + key + "' must be a string");
    return n.Scalar();
  }

  Cell cell(const YAML::Node& n, const std::string& key, int size) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, "'" + key + "' must be a cell [i, j]");
    const long i = integer(n[0], key + "[0]", -1000000000L, 1000000000L);
    const long j = integer(n[1], key + "[1]", -1000000000L, 1000000000L);
    if (i < 0 || j < 0 || i >= size || j >= size) {
      fail(n, "'" + key + "' = [" + std::to_string(i) + ", " + std::to_string(j) + "] is outside the " +
                  std::to_string(size) + "x" + std::to_string(size) + " grid");
    }
    return {static_cast<int>(i), static_cast<int>(j)};
  }

  /// Flattens a map of numbers/booleans (nested maps become dotted keys) into a ParamSet.
  void params(const YAML::Node& map, const std::string& prefix, ParamSet& out, const std::set<std::string>& skip) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (prefix.empty() && skip.count(k)) continue;
      const std::string key = prefix.empty() ? k : prefix + "." + k;
      const YAML::Node v = it->second;
      if (v.IsMap()) {
        params(v, key, out, skip);
        continue;
      }
      if (!v.IsScalar()) fail(v, "'" + key + "' must be a number");
      ParamSet::Entry e;
      const YAML::Mark m = v.Mark();
      e.line = from_cli(v) ? 0 : m.line + 1;
      e.col = from_cli(v) ? 0 : m.column + 1;
      bool b = false;
      if (YAML::convert<bool>::decode(v, b) && v.Scalar() != "0" && v.Scalar() != "1") {
        e.value = b ? 1.0 : 0.0;
      } else {
        e.value = number(v, key, true);
      }
      out.values[key] = e;
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<YAML::Node> cli_;  // nodes that came from --set (their marks point into the override text)
};

/// Collects a node and all its descendants.
void collect(const YAML::Node& n, std::vector<YAML::Node>& out) {
  out.push_back(n);
  if (n.IsSequence()) {
    for (const auto& c : n) collect(c, out);
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      collect(it->first, out);
      collect(it->second, out);
    }
  }
}

YAML::Node apply_override(YAML::Node root, const Override& o) {
  std::vector<std::string> parts;
  std::stringstream ss(o.key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw InputError("--set", 0, 0, "empty component in key '" + o.key + "'");
    parts.push_back(p);
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set", 0, 0, "cannot parse value of '" + o.key + "': " + e.msg);
  }
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[parts[i]];
    if (!next.IsMap()) {
      // A scalar like `dynamics: box2d` can be refined by `--set dynamics.x=...`: not supported.
      throw InputError("--set", 0, 0, "'" + o.key + "': '" + parts[i] + "' is not a map");
    }
    node.reset(next);
  }
  node[parts.back()] = value;
  return value;
}

const std::set<std::string> kTopKeys = {"grid", "vehicles", "limits", "hub", "physics", "dynamics", "planner",
                                        "seed", "duration", "outputs"};

Scenario parse_root(YAML::Node root, const std::string& file, std::vector<YAML::Node> from_cli) {
  Reader rd(file, std::move(from_cli));
  if (!root || root.IsNull()) throw InputError(file, 1, 1, "empty scenario: expected a map with at least 'grid'");
  if (!root.IsMap()) rd.fail(root, "a scenario must be a YAML map of sections (grid, vehicles, ...)");
  rd.check_keys(root, kTopKeys, "the scenario");
  Scenario sc;
  sc.file = file;

  // grid
  const YAML::Node grid = root["grid"];
  if (!grid) throw InputError(file, 1, 1, "missing required section 'grid'");
  rd.require_map(grid, "grid");
  rd.check_keys(grid, {"size", "wrap"}, "'grid'");
  if (!grid["size"]) rd.fail(grid, "missing required key 'grid.size'");
  sc.grid_size = static_cast<int>(rd.integer(grid["size"], "grid.size", 1, 4096));
  if (sc.grid_size < 2) rd.fail(grid["size"], "'grid.size' must be at least 2");
  if (grid["wrap"]) sc.wrap = rd.boolean(grid["wrap"], "grid.wrap");
  const long cells = static_cast<long>(sc.grid_size) * sc.grid_size;

  // vehicles
  const YAML::Node veh = root["vehicles"];
  if (!veh) throw InputError(file, 1, 1, "missing required section 'vehicles'");
  rd.require_map(veh, "vehicles");
  rd.check_keys(veh, {"count", "list", "footprint"}, "'vehicles'");
  if (veh["count"] && veh["list"]) rd.fail(veh["list"], "give either 'vehicles.count' or 'vehicles.list', not both");
  if (veh["list"]) {
    const YAML::Node list = veh["list"];
    if (!list.IsSequence() || list.size() == 0) rd.fail(list, "'vehicles.list' must be a non-empty list");
    std::set<int> starts;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const YAML::Node v = list[k];
      const std::string name = "vehicles.list[" + std::to_string(k) + "]";
      rd.require_map(v, name);
      rd.check_keys(v, {"start", "heading", "targets"}, "'" + name + "'");
      if (!v["start"]) rd.fail(v, "missing required key '" + name + ".start'");
      VehicleDef d;
      d.start = rd.cell(v["start"], name + ".start", sc.grid_size);
      if (!starts.insert(d.start.j * sc.grid_size + d.start.i).second) {
        rd.fail(v["start"], "two vehicles start on cell [" + std::to_string(d.start.i) + ", " +
                                std::to_string(d.start.j) + "]");
      }
      if (v["heading"]) {
        const std::string h = rd.string(v["heading"], name + ".heading");
        if (h == "H" || h == "h") d.heading = Orient::H;
        else if (h == "V" || h == "v") d.heading = Orient::V;
        else rd.fail(v["heading"], "'" + name + ".heading' must be H or V, got '" + h + "'");
      }
      if (v["targets"]) {
        const YAML::Node t = v["targets"];
        if (!t.IsSequence()) rd.fail(t, "'" + name + ".targets' must be a list of cells");
        d.random_targets = false;
        for (std::size_t m = 0; m < t.size(); ++m) {
          d.targets.push_back(rd.cell(t[m], name + ".targets[" + std::to_string(m) + "]", sc.grid_size));
        }
      }
      sc.vehicles.push_back(d);
    }
    sc.vehicle_count = static_cast<int>(sc.vehicles.size());
  } else {
    if (!veh["count"]) rd.fail(veh, "missing required key 'vehicles.count' (or 'vehicles.list')");
    const long n = rd.integer(veh["count"], "vehicles.count", 0, 1000000000000L);
    if (n < 1) rd.fail(veh["count"], "'vehicles.count' must be at least 1");
    if (n > cells) {
      rd.fail(veh["count"], "'vehicles.count' = " + std::to_string(n) + " is more than the " + std::to_string(cells) +
                                " cells of the grid");
    }
    sc.vehicle_count = static_cast<int>(n);
  }
  if (static_cast<long>(sc.vehicle_count) > cells) {
    rd.fail(veh, "more vehicles than cells");
  }
  if (veh["footprint"]) {
    const YAML::Node fp = veh["footprint"];
    rd.require_map(fp, "vehicles.footprint");
    rd.check_keys(fp, {"length", "width"}, "'vehicles.footprint'");
    if (fp["length"]) sc.footprint.length = rd.positive(fp["length"], "vehicles.footprint.length");
    if (fp["width"]) sc.footprint.width = rd.positive(fp["width"], "vehicles.footprint.width");
    if (sc.footprint.half_diagonal() >= 0.5) {
      rd.fail(fp, "the footprint's half-diagonal must be below 0.5 cells so a vehicle can turn inside its cell");
    }
  }

  // limits
  if (const YAML::Node lim = root["limits"]) {
    rd.require_map(lim, "limits");
    rd.check_keys(lim, {"v_max", "u_max", "omega_max", "alpha_max"}, "'limits'");
    if (lim["v_max"]) sc.limits.v_max = rd.positive(lim["v_max"], "limits.v_max");
    if (lim["u_max"]) sc.limits.u_max = rd.positive(lim["u_max"], "limits.u_max");
    if (lim["omega_max"]) sc.limits.omega_max = rd.positive(lim["omega_max"], "limits.omega_max");
    if (lim["alpha_max"]) sc.limits.alpha_max = rd.positive(lim["alpha_max"], "limits.alpha_max");
  }

  // hub, physics
  if (const YAML::Node hub = root["hub"]) {
    rd.require_map(hub, "hub");
    rd.check_keys(hub, {"period"}, "'hub'");
    if (hub["period"]) sc.hub_period = rd.positive(hub["period"], "hub.period");
  }
  if (const YAML::Node ph = root["physics"]) {
    rd.require_map(ph, "physics");
    if (ph["dt"]) sc.dt = rd.positive(ph["dt"], "physics.dt");
    sc.physics.file = file;
    rd.params(ph, "", sc.physics, {"dt"});
  }
  if (sc.dt > 0.1) rd.fail(root["physics"]["dt"], "'physics.dt' must be at most 0.1 s");
  const double ratio = sc.hub_period / sc.dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1) {
    const YAML::Node where = root["hub"] ? root["hub"] : root;
    rd.fail(where, "'hub.period' must be a whole multiple of 'physics.dt'");
  }
  if (const YAML::Node dn = root["dynamics"]) {
    sc.dynamics = rd.string(dn, "dynamics");
    sc.dynamics_line = rd.from_cli(dn) ? 0 : dn.Mark().line + 1;
    sc.dynamics_col = rd.from_cli(dn) ? 0 : dn.Mark().column + 1;
  }

  // planner
  if (const YAML::Node pl = root["planner"]) {
    sc.planner.common.file = file;
    if (pl.IsScalar()) {
      sc.planner.name = pl.Scalar();
      sc.planner.line = rd.from_cli(pl) ? 0 : pl.Mark().line + 1;
      sc.planner.col = rd.from_cli(pl) ? 0 : pl.Mark().column + 1;
    } else {
      rd.require_map(pl, "planner");
      if (!pl["name"]) rd.fail(pl, "missing required key 'planner.name'");
      sc.planner.name = rd.string(pl["name"], "planner.name");
      sc.planner.line = rd.from_cli(pl["name"]) ? 0 : pl["name"].Mark().line + 1;
      sc.planner.col = rd.from_cli(pl["name"]) ? 0 : pl["name"].Mark().column + 1;
      // Sub-maps named after a planner are per-planner blocks; everything else is common.
      static const std::set<std::string> kPlanners = {"astar", "myopic", "rba", "fha", "aha", "whca"};
      std::set<std::string> skip = {"name"};
      for (auto it = pl.begin(); it != pl.end(); ++it) {
        const std::string k = it->first.Scalar();
        if (kPlanners.count(k)) {
          skip.insert(k);
          rd.require_map(it->second, "planner." + k);
          ParamSet block;
          block.file = file;
          rd.params(it->second, "", block, {});
          sc.planner.blocks[k] = block;
        }
      }
      rd.params(pl, "", sc.planner.common, skip);
    }
  }

  if (root["seed"]) sc.seed = static_cast<std::uint64_t>(rd.integer(root["seed"], "seed", 0, 9007199254740991L));
  if (root["duration"]) {
    sc.duration = rd.positive(root["duration"], "duration");
    if (sc.duration > 1e7) rd.fail(root["duration"], "'duration' is absurdly long (more than 1e7 s)");
  }
  if (const YAML::Node out = root["outputs"]) {
    rd.require_map(out, "outputs");
    rd.check_keys(out, {"json"}, "'outputs'");
    if (out["json"]) sc.json_out = rd.string(out["json"], "outputs.json");
  }

  // Explicit targets on a bounded grid must be free cells etc. (obstacles come with maps).
  return sc;
}

}  // namespace

ParamSet PlannerDef::effective(const std::string& which) const {
  auto it = blocks.find(which);
  return it == blocks.end() ? common : common.merged(it->second);
}

Grid Scenario::make_grid() const { return Grid(grid_size, wrap); }

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", 0, 0, "expected key=value, got '" + text + "'");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& yaml, const std::string& name, const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, "cannot read YAML: " + e.msg);
  }
  if (!overrides.empty()) {
    if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw InputError(name, 1, 1, "a scenario must be a YAML map of sections (grid, vehicles, ...)");
  }
  std::vector<YAML::Node> from_cli;
  for (const Override& o : overrides) collect(apply_override(root, o), from_cli);
  try {
    return parse_root(root, name, std::move(from_cli));
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, 0, 0, "is a directory, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open scenario file");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  if (text.find('\0') != std::string::npos) throw InputError(path, 1, 1, "binary data: not a YAML scenario");
  return parse_scenario(text, path, overrides);
}

}  // namespace hw
