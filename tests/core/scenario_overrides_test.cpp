// `--set` overrides (src/core/scenario_overrides.*): applied to the YAML tree, their nodes reported as the
// command line's.
#include "src/core/scenario_overrides.hpp"

#include <gtest/gtest.h>

#include "src/core/input_error.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {

TEST(ScenarioOverrides, SetsNestedKeysAndReturnsTheirNodes) {
  YAML::Node root = load_yaml("grid: {size: 4}\n", "f.yaml");
  const std::vector<YAML::Node> cli =
      apply_overrides(root, {parse_override("grid.size=6"), parse_override("planner.aha.delta_h={a: 1}")});
  EXPECT_EQ(root["grid"]["size"].as<int>(), 6);
  EXPECT_EQ(root["planner"]["aha"]["delta_h"]["a"].as<int>(), 1);
  const YamlReader rd("f.yaml", cli);
  EXPECT_TRUE(rd.from_cli(root["grid"]["size"]));
  EXPECT_TRUE(rd.from_cli(root["planner"]["aha"]["delta_h"]["a"]));  // descendants of a value too
  EXPECT_FALSE(rd.from_cli(root["grid"]));
}

TEST(ScenarioOverrides, BadKeysAreCommandLineErrors) {
  YAML::Node root = load_yaml("dynamics: box2d\n", "f.yaml");
  EXPECT_THROW(apply_overrides(root, {parse_override("dynamics.x=1")}), InputError);  // through a scalar
  EXPECT_THROW(apply_overrides(root, {parse_override("a..b=1")}), InputError);        // empty component
  EXPECT_THROW(parse_override("novalue"), InputError);
}

}  // namespace hw
