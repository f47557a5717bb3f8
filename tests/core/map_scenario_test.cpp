// Scenario keys of bounded maps: map.file / map.warehouse, grid.obstacles, missions, limits.accel, reachability.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/core/input_error.hpp"
#include "src/core/scenario.hpp"

namespace hw {
namespace {

std::string where(const std::string& yaml) {
  try {
    parse_scenario(yaml, "s.yaml", planner_catalog());
  } catch (const InputError& e) {
    return std::to_string(e.line()) + ":" + std::to_string(e.col());
  }
  return "";
}

std::string message(const std::string& yaml) {
  try {
    parse_scenario(yaml, "s.yaml", planner_catalog());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MapScenario, WarehouseGeneratorSetsSizeObstaclesEndpointsHomes) {
  const Scenario sc = parse_scenario(
      "map: {warehouse: {}}\nmissions: {targets: endpoints, starts: homes}\nvehicles: {count: 100}\n", "s.yaml", planner_catalog());
  EXPECT_EQ(sc.grid_size, 46);
  EXPECT_EQ(sc.grid_height, 33);
  EXPECT_FALSE(sc.wrap);
  EXPECT_EQ(sc.endpoints.size(), 480u);
  EXPECT_EQ(sc.homes.size(), 192u);
  EXPECT_EQ(sc.targets, TargetCells::Endpoints);
  EXPECT_EQ(sc.starts, StartCells::Homes);
  const Grid g = sc.make_grid();
  EXPECT_EQ(g.width(), 46);
  EXPECT_EQ(g.height(), 33);
  EXPECT_EQ(g.free_cells(), 46 * 33 - 240);
  EXPECT_TRUE(g.blocked({7, 2}));   // first shelf cell of the first shelf row
  EXPECT_FALSE(g.blocked({17, 2}));  // the open column between blocks
}

TEST(MapScenario, MapFileIsRelativeToTheScenario) {
  const std::string path = std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/warehouse/kiva_file.yaml";
  const Scenario sc = load_scenario(path, planner_catalog());
  EXPECT_EQ(sc.grid_size, 46);
  EXPECT_EQ(sc.grid_height, 33);
  EXPECT_EQ(sc.endpoints.size(), 480u);
}

TEST(MapScenario, ObstaclesOnAPlainGrid) {
  const Scenario sc =
      parse_scenario("grid: {size: 5, wrap: false, obstacles: [[1, 1], [3, 2]]}\nvehicles: {count: 3}\n", "s.yaml", planner_catalog());
  const Grid g = sc.make_grid();
  EXPECT_TRUE(g.blocked({1, 1}));
  EXPECT_TRUE(g.blocked({3, 2}));
  EXPECT_EQ(g.free_cells(), 23);
}

TEST(MapScenario, BadMapKeysAreLocated) {
  EXPECT_EQ(where("map: {warehouse: {blocks: 0}}\nvehicles: {count: 1}\n"), "1:27");
  EXPECT_EQ(where("map: {file: no_such.map}\nvehicles: {count: 1}\n"), "1:13");
  EXPECT_EQ(where("map: {warehouse: {}, size: 3}\nvehicles: {count: 1}\n"), "1:22");
  EXPECT_EQ(where("grid: {wrap: true}\nmap: {warehouse: {}}\nvehicles: {count: 1}\n"), "1:14");
  EXPECT_EQ(where("map: {warehouse: {}}\nmissions: {targets: shelves}\nvehicles: {count: 1}\n"), "2:21");
  EXPECT_EQ(where("grid: {size: 5}\nmissions: {targets: endpoints}\nvehicles: {count: 1}\n"), "2:21");
  EXPECT_EQ(where("map: {warehouse: {}}\nmissions: {starts: homes}\nvehicles: {count: 193}\n"), "3:19");
  EXPECT_EQ(where("grid: {size: 4, wrap: false, obstacles: [[1, 1]]}\n"
                  "vehicles: {list: [{start: [1, 1]}]}\n"),
            "2:27");
}

TEST(MapScenario, UnreachableTargetsAreScenarioErrors) {
  // Cell [0, 0] is walled in by [1, 0] and [0, 1].
  const std::string walls = "grid: {size: 4, wrap: false, obstacles: [[1, 0], [0, 1]]}\n";
  EXPECT_EQ(where(walls + "vehicles: {list: [{start: [3, 3], targets: [[2, 2], [0, 0]]}]}\n"), "2:53");
  EXPECT_NE(message(walls + "vehicles: {list: [{start: [3, 3], targets: [[0, 0]]}]}\n").find("cannot be reached"),
            std::string::npos);
  // Random targets over free cells include the pocket: an error at the grid section.
  EXPECT_NE(message(walls + "vehicles: {count: 2}\n").find("cannot be reached"), std::string::npos);
  // Reachable targets are fine.
  EXPECT_EQ(where(walls + "vehicles: {list: [{start: [3, 3], targets: [[2, 2], [1, 1]]}]}\n"), "");
}

TEST(MapScenario, AccelInfIsUnitTime) {
  const Scenario sc = parse_scenario("grid: {size: 5}\nvehicles: {count: 1}\nlimits: {accel: inf}\n", "s.yaml", planner_catalog());
  EXPECT_TRUE(sc.limits.unit_time);
  EXPECT_TRUE(std::isinf(sc.limits.u_max));
  EXPECT_FALSE(parse_scenario("grid: {size: 5}\nvehicles: {count: 1}\n", "s.yaml", planner_catalog()).limits.unit_time);
  EXPECT_EQ(where("grid: {size: 5}\nvehicles: {count: 1}\nlimits: {accel: 3}\n"), "3:17");
  EXPECT_EQ(where("grid: {size: 5}\nvehicles: {count: 1}\nlimits: {accel: inf, u_max: 2}\n"), "3:17");
}

}  // namespace hw
