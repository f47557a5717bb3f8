#include "src/core/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "src/core/input_error.hpp"
#include "src/core/map_data.hpp"
#include "src/core/map_generator.hpp"
#include "src/core/map_io.hpp"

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

  void check_unique(const YAML::Node& map, const std::string& where) const {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!seen.insert(it->first.Scalar()).second) fail(it->first, "duplicate key '" + it->first.Scalar() + "' in " + where);
    }
  }

  void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& where) const {
    check_unique(map, where);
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

  Cell cell(const YAML::Node& n, const std::string& key, int size, int height = 0) const {
    if (height <= 0) height = size;
    if (!n.IsSequence() || n.size() != 2) fail(n, "'" + key + "' must be a cell [i, j]");
    const long i = integer(n[0], key + "[0]", -1000000000L, 1000000000L);
    const long j = integer(n[1], key + "[1]", -1000000000L, 1000000000L);
    if (i < 0 || j < 0 || i >= size || j >= height) {
      fail(n, "'" + key + "' = [" + std::to_string(i) + ", " + std::to_string(j) + "] is outside the " +
                  std::to_string(size) + "x" + std::to_string(height) + " grid");
    }
    return {static_cast<int>(i), static_cast<int>(j)};
  }

  /// Flattens a map of numbers/booleans (nested maps become dotted keys) into a ParamSet.
  void params(const YAML::Node& map, const std::string& prefix, ParamSet& out, const std::set<std::string>& skip) const {
    check_unique(map, prefix.empty() ? "a parameter block" : "'" + prefix + "'");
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
                                        "seed", "duration", "outputs", "map", "missions", "faults", "monitor"};

/// True for the YAML spellings of infinity accepted by `limits.accel`.
bool is_infinity(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  const std::string& v = n.Scalar();
  return v == "inf" || v == "+inf" || v == ".inf" || v == "+.inf" || v == ".Inf" || v == ".INF" || v == "Inf" ||
         v == "infinity" || v == "Infinity";
}

/// Reads `map:` ({file: PATH} or {warehouse: {...}}) into the scenario: size, obstacles, endpoints, homes.
void parse_map(const Reader& rd, const YAML::Node& mp, Scenario& sc) {
  rd.require_map(mp, "map");
  rd.check_keys(mp, {"file", "warehouse"}, "'map'");
  if (mp["file"] && mp["warehouse"]) rd.fail(mp, "give either 'map.file' or 'map.warehouse', not both");
  MapData m;
  if (mp["file"]) {
    namespace fs = std::filesystem;
    fs::path path = rd.string(mp["file"], "map.file");
    if (path.is_relative() && sc.file != "<inline>") path = fs::path(sc.file).parent_path() / path;
    std::error_code ec;
    if (!fs::exists(path, ec)) rd.fail(mp["file"], "map file '" + path.string() + "' does not exist");
    m = load_map_file(path.lexically_normal().string());
    sc.map_source = "file " + path.lexically_normal().string();
  } else if (mp["warehouse"]) {
    const YAML::Node w = mp["warehouse"];
    WarehouseParams p;
    if (!w.IsNull()) {
      rd.require_map(w, "map.warehouse");
      rd.check_keys(w, {"shelf_rows", "blocks", "block_length", "home_pairs"}, "'map.warehouse'");
      if (w["shelf_rows"]) p.shelf_rows = static_cast<int>(rd.integer(w["shelf_rows"], "map.warehouse.shelf_rows", 1, 1000));
      if (w["blocks"]) p.blocks = static_cast<int>(rd.integer(w["blocks"], "map.warehouse.blocks", 1, 1000));
      if (w["block_length"]) {
        p.block_length = static_cast<int>(rd.integer(w["block_length"], "map.warehouse.block_length", 1, 1000));
      }
      if (w["home_pairs"]) p.home_pairs = static_cast<int>(rd.integer(w["home_pairs"], "map.warehouse.home_pairs", 0, 100));
    }
    if (warehouse_width(p) > kMaxMapSide || warehouse_height(p) > kMaxMapSide) {
      rd.fail(w, "the generated warehouse would be larger than " + std::to_string(kMaxMapSide) + " cells on a side");
    }
    m = generate_warehouse(p);
    sc.map_source = "warehouse";
  } else {
    rd.fail(mp, "'map' needs 'file' or 'warehouse'");
  }
  if (m.width < 2 && m.height < 2) rd.fail(mp, "the map must have at least two cells");
  sc.grid_size = m.width;
  sc.grid_height = m.height;
  sc.wrap = false;
  sc.blocked = std::move(m.blocked);
  sc.endpoints = std::move(m.endpoints);
  sc.homes = std::move(m.homes);
}

std::string cell_text(Cell c) { return "[" + std::to_string(c.i) + ", " + std::to_string(c.j) + "]"; }

Scenario parse_root(YAML::Node root, const std::string& file, std::vector<YAML::Node> from_cli) {
  Reader rd(file, std::move(from_cli));
  if (!root || root.IsNull()) throw InputError(file, 1, 1, "empty scenario: expected a map with at least 'grid'");
  if (!root.IsMap()) rd.fail(root, "a scenario must be a YAML map of sections (grid, vehicles, ...)");
  rd.check_keys(root, kTopKeys, "the scenario");
  Scenario sc;
  sc.file = file;

  // grid (or a map)
  const YAML::Node grid = root["grid"];
  const YAML::Node map_node = root["map"];
  if (!grid && !map_node) throw InputError(file, 1, 1, "missing required section 'grid' (or 'map')");
  if (grid) {
    rd.require_map(grid, "grid");
    rd.check_keys(grid, {"size", "wrap", "obstacles"}, "'grid'");
  }
  if (map_node) {
    if (grid && grid["size"]) rd.fail(grid["size"], "'grid.size' cannot be given with 'map': the map sets the size");
    if (grid && grid["wrap"] && rd.boolean(grid["wrap"], "grid.wrap")) {
      rd.fail(grid["wrap"], "maps are bounded: 'grid.wrap' must be false with 'map'");
    }
    parse_map(rd, map_node, sc);
  } else {
    if (!grid["size"]) rd.fail(grid, "missing required key 'grid.size'");
    sc.grid_size = static_cast<int>(rd.integer(grid["size"], "grid.size", 1, 4096));
    if (sc.grid_size < 2) rd.fail(grid["size"], "'grid.size' must be at least 2");
    if (grid["wrap"]) sc.wrap = rd.boolean(grid["wrap"], "grid.wrap");
  }
  const int grid_h = sc.grid_height > 0 ? sc.grid_height : sc.grid_size;
  if (grid && grid["obstacles"]) {
    const YAML::Node obs = grid["obstacles"];
    if (!obs.IsSequence()) rd.fail(obs, "'grid.obstacles' must be a list of cells [i, j]");
    if (sc.blocked.empty()) sc.blocked.assign(static_cast<std::size_t>(sc.grid_size) * grid_h, 0);
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const Cell c = rd.cell(obs[k], "grid.obstacles[" + std::to_string(k) + "]", sc.grid_size, grid_h);
      sc.blocked[static_cast<std::size_t>(c.j) * sc.grid_size + c.i] = 1;
    }
  }
  const Grid world = sc.make_grid();
  const std::vector<int> comp = free_components(world);
  const long cells = world.free_cells();
  if (cells < 1) rd.fail(map_node ? map_node : grid, "every cell of the grid is an obstacle");

  // missions
  if (const YAML::Node mi = root["missions"]) {
    rd.require_map(mi, "missions");
    rd.check_keys(mi, {"targets", "starts"}, "'missions'");
    if (mi["targets"]) {
      const std::string t = rd.string(mi["targets"], "missions.targets");
      if (t == "free") sc.targets = TargetCells::Free;
      else if (t == "endpoints") sc.targets = TargetCells::Endpoints;
      else rd.fail(mi["targets"], "'missions.targets' must be 'free' or 'endpoints', got '" + t + "'");
      if (sc.targets == TargetCells::Endpoints && sc.endpoints.size() < 2) {
        rd.fail(mi["targets"], "'missions.targets: endpoints' needs a map with at least two endpoint cells ('e')");
      }
    }
    if (mi["starts"]) {
      const std::string t = rd.string(mi["starts"], "missions.starts");
      if (t == "free") sc.starts = StartCells::Free;
      else if (t == "homes") sc.starts = StartCells::Homes;
      else rd.fail(mi["starts"], "'missions.starts' must be 'free' or 'homes', got '" + t + "'");
      if (sc.starts == StartCells::Homes && sc.homes.empty()) {
        rd.fail(mi["starts"], "'missions.starts: homes' needs a map with home cells ('r')");
      }
    }
  }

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
      d.start = rd.cell(v["start"], name + ".start", sc.grid_size, grid_h);
      if (world.blocked(d.start)) rd.fail(v["start"], "'" + name + ".start' " + cell_text(d.start) + " is an obstacle");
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
          d.targets.push_back(rd.cell(t[m], name + ".targets[" + std::to_string(m) + "]", sc.grid_size, grid_h));
          const Cell tc = d.targets.back();
          if (world.blocked(tc)) rd.fail(t[m], "target " + cell_text(tc) + " is an obstacle");
          if (comp[world.index(tc)] != comp[world.index(d.start)]) {
            rd.fail(t[m], "target " + cell_text(tc) + " cannot be reached from the start " + cell_text(d.start));
          }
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
                                " free cells of the grid");
    }
    if (sc.starts == StartCells::Homes && n > static_cast<long>(sc.homes.size())) {
      rd.fail(veh["count"], "'vehicles.count' = " + std::to_string(n) + " is more than the " +
                                std::to_string(sc.homes.size()) + " home cells of the map ('missions.starts: homes')");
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
  if (const YAML::Node f = root["faults"]) {
    rd.require_map(f, "faults");
    rd.check_keys(f, {"failures", "random_failures", "inactive_every", "hub_delay_rounds", "lost_grant", "lost_release"},
                  "'faults'");
    FaultsDef& fd = sc.faults;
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
      rd.check_keys(ie, {"missions", "duration"}, "'faults.inactive_every'");
      if (ie["missions"]) fd.every_missions = static_cast<int>(rd.integer(ie["missions"], "faults.inactive_every.missions", 0, 1000000));
      if (ie["duration"]) fd.every_duration = rd.positive(ie["duration"], "faults.inactive_every.duration");
    }
    if (f["hub_delay_rounds"]) fd.hub_delay_rounds = static_cast<int>(rd.integer(f["hub_delay_rounds"], "faults.hub_delay_rounds", 0, 1000));
    for (const char* key : {"lost_grant", "lost_release"}) {
      if (!f[key]) continue;
      const double p = rd.number(f[key], std::string("faults.") + key);
      if (p < 0 || p > 1) rd.fail(f[key], std::string("'faults.") + key + "' is a probability in [0, 1]");
      (std::string(key) == "lost_grant" ? fd.lost_grant : fd.lost_release) = p;
    }
  }
  if (const YAML::Node mo = root["monitor"]) {
    rd.require_map(mo, "monitor");
    rd.check_keys(mo, {"stall_after", "timeline_period"}, "'monitor'");
    if (mo["stall_after"]) sc.monitor.stall_after = rd.positive(mo["stall_after"], "monitor.stall_after");
    if (mo["timeline_period"]) {
      sc.monitor.timeline_period = rd.positive(mo["timeline_period"], "monitor.timeline_period");
      if (sc.monitor.timeline_period < 0.1) rd.fail(mo["timeline_period"], "'monitor.timeline_period' must be at least 0.1 s");
    }
  }
  if (const YAML::Node out = root["outputs"]) {
    rd.require_map(out, "outputs");
    rd.check_keys(out, {"json"}, "'outputs'");
    if (out["json"]) sc.json_out = rd.string(out["json"], "outputs.json");
  }

  // Random targets and starts must all lie in one connected part of the floor, or some mission cannot be done.
  {
    std::vector<int> need;
    bool random_targets = sc.vehicles.empty();
    for (const VehicleDef& d : sc.vehicles) {
      if (!d.random_targets) continue;
      random_targets = true;
      need.push_back(world.index(d.start));
    }
    if (random_targets) {
      if (sc.targets == TargetCells::Endpoints) {
        need.insert(need.end(), sc.endpoints.begin(), sc.endpoints.end());
      } else {
        for (int c = 0; c < world.cells(); ++c)
          if (comp[c] >= 0) need.push_back(c);
      }
      if (sc.targets == TargetCells::Free && cells < 2) rd.fail(map_node ? map_node : grid, "fewer than two free cells");
    }
    if (sc.vehicles.empty() && sc.starts == StartCells::Homes) need.insert(need.end(), sc.homes.begin(), sc.homes.end());
    if (sc.vehicles.empty() && sc.starts == StartCells::Free) {
      for (int c = 0; c < world.cells(); ++c)
        if (comp[c] >= 0) need.push_back(c);
    }
    for (int c : need) {
      if (comp[c] == comp[need.front()]) continue;
      const YAML::Node where = map_node ? map_node : (grid ? grid : root);
      rd.fail(where, "cell " + cell_text(world.cell(c)) + " cannot be reached from cell " +
                         cell_text(world.cell(need.front())) +
                         ": every random target and start must be reachable (obstacles cut the floor in parts)");
    }
  }
  return sc;
}

}  // namespace

ParamSet PlannerDef::effective(const std::string& which) const {
  auto it = blocks.find(which);
  return it == blocks.end() ? common : common.merged(it->second);
}

Grid Scenario::make_grid() const {
  return Grid(grid_size, grid_height > 0 ? grid_height : grid_size, wrap, blocked);
}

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
