// The fleet sections (src/core/scenario_fleet.*): parse_missions and parse_vehicles called directly.
#include "src/core/scenario_fleet.hpp"

#include <gtest/gtest.h>

#include "src/core/input_error.hpp"

namespace hw {

TEST(ScenarioFleet, ListedVehiclesAreCheckedAgainstTheFloor) {
  const YAML::Node root = load_yaml(
      "grid: {size: 4, wrap: false, obstacles: [[1, 0], [1, 1], [1, 2], [1, 3]]}\n"
      "vehicles: {list: [{start: [0, 0], heading: V, targets: [[0, 3]]}, {start: [3, 0], targets: [[0, 1]]}]}\n",
      "f.yaml");
  const YamlReader rd("f.yaml", {});
  Scenario sc;
  const Floor f = parse_floor(rd, root, sc);
  try {
    parse_vehicles(rd, root, f, sc);
    FAIL() << "a target behind the wall accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("target [0, 1] cannot be reached from the start [3, 0]"), std::string::npos)
        << e.what();
  }
  ASSERT_EQ(sc.vehicles.size(), 1u);  // the first one was read
  EXPECT_EQ(sc.vehicles[0].heading, Orient::V);
  EXPECT_FALSE(sc.vehicles[0].random_targets);
}

TEST(ScenarioFleet, CountAndMissions) {
  const YAML::Node root = load_yaml("grid: {size: 3}\nvehicles: {count: 9}\nmissions: {starts: free}\n", "f.yaml");
  const YamlReader rd("f.yaml", {});
  Scenario sc;
  const Floor f = parse_floor(rd, root, sc);
  parse_missions(rd, root, sc);
  parse_vehicles(rd, root, f, sc);
  EXPECT_EQ(sc.vehicle_count, 9);
  EXPECT_EQ(sc.starts, StartCells::Free);
  const YAML::Node homes = load_yaml("grid: {size: 3}\nmissions: {starts: homes}\n", "f.yaml");
  Scenario sh;
  EXPECT_THROW(parse_missions(rd, homes, sh), InputError);  // a plain grid has no home cells
}

}  // namespace hw
