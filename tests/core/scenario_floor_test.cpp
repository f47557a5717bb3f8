// The floor sections (src/core/scenario_floor.*): parse_floor and check_reachable called directly.
#include "src/core/scenario_floor.hpp"

#include <gtest/gtest.h>

#include "src/core/input_error.hpp"

namespace hw {

TEST(ScenarioFloor, ObstaclesAndComponentsOfAGrid) {
  const YAML::Node root = load_yaml("grid: {size: 4, wrap: false, obstacles: [[1, 0], [1, 1], [1, 2], [1, 3]]}\n", "f.yaml");
  const YamlReader rd("f.yaml", {});
  Scenario sc;
  const Floor f = parse_floor(rd, root, sc);
  EXPECT_EQ(sc.grid_size, 4);
  EXPECT_FALSE(sc.wrap);
  EXPECT_EQ(f.cells, 12);
  EXPECT_EQ(f.height, 4);
  EXPECT_TRUE(f.world.blocked({1, 2}));
  EXPECT_NE(f.comp[f.world.index({0, 0})], f.comp[f.world.index({2, 0})]);  // the wall cuts the floor in two
  EXPECT_EQ(f.comp[f.world.index({2, 0})], f.comp[f.world.index({3, 3})]);
  // Random starts anywhere on a floor cut in two: reported at the grid section.
  try {
    check_reachable(rd, root, f, sc);
    FAIL() << "a cut floor accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1) << e.what();
    EXPECT_EQ(e.col(), 7) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFloor, AllObstaclesIsAnError) {
  const YAML::Node root = load_yaml("grid: {size: 2, obstacles: [[0, 0], [1, 0], [0, 1], [1, 1]]}\n", "f.yaml");
  Scenario sc;
  EXPECT_THROW(parse_floor(YamlReader("f.yaml", {}), root, sc), InputError);
}

}  // namespace hw
