#include "src/core/scenario_fleet.hpp"

#include <set>
#include <string>

#include "src/core/input_error.hpp"

namespace hw {

void parse_missions(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const YAML::Node mi = root["missions"];
  if (!mi) return;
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

void parse_vehicles(const YamlReader& rd, YAML::Node root, const Floor& floor, Scenario& sc) {
  const Grid& world = floor.world;
  const std::vector<int>& comp = floor.comp;
  const long cells = floor.cells;
  const int grid_h = floor.height;
  const YAML::Node veh = root["vehicles"];
  if (!veh) throw InputError(rd.file(), 1, 1, "missing required section 'vehicles'");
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
}

}  // namespace hw
