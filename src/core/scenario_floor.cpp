#include "src/core/scenario_floor.hpp"

#include <filesystem>

#include "src/core/input_error.hpp"
#include "src/core/map_data.hpp"
#include "src/core/map_generator.hpp"
#include "src/core/map_io.hpp"

namespace hw {
namespace {

/// Reads `map:` ({file: PATH} or {warehouse: {...}}) into the scenario: size, obstacles, endpoints, homes.
void parse_map(const YamlReader& rd, const YAML::Node& mp, Scenario& sc) {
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

}  // namespace

std::string cell_text(Cell c) { return "[" + std::to_string(c.i) + ", " + std::to_string(c.j) + "]"; }

Floor parse_floor(const YamlReader& rd, YAML::Node root, Scenario& sc) {
  const std::string& file = rd.file();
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
  Floor f{sc.make_grid(), {}, 0, grid_h, grid, map_node};
  f.comp = free_components(f.world);
  f.cells = f.world.free_cells();
  if (f.cells < 1) rd.fail(map_node ? map_node : grid, "every cell of the grid is an obstacle");
  return f;
}

void check_reachable(const YamlReader& rd, YAML::Node root, const Floor& floor, const Scenario& sc) {
  const Grid& world = floor.world;
  const std::vector<int>& comp = floor.comp;
  const YAML::Node& grid = floor.grid;
  const YAML::Node& map_node = floor.map;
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
    if (sc.targets == TargetCells::Free && floor.cells < 2) rd.fail(map_node ? map_node : grid, "fewer than two free cells");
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

}  // namespace hw
