// The small sections (src/core/scenario_sections.*), each parser called directly.
#include "src/core/scenario_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/input_error.hpp"

namespace hw {

TEST(ScenarioSections, EachSectionFillsItsPart) {
  const YAML::Node root = load_yaml(R"(
limits: {accel: inf, v_max: 2}
hub: {period: 0.2}
physics: {dt: 0.02, gain: 3}
dynamics: ideal
planner: {name: astar, replan_after: 4, astar: {k: 1}}
seed: 7
duration: 33
monitor: {stall_after: 5, timeline_period: 2}
outputs: {json: o.json}
)",
                                    "f.yaml");
  const YamlReader rd("f.yaml", {});
  Scenario sc;
  parse_limits(rd, root, sc);
  EXPECT_TRUE(sc.limits.unit_time);
  EXPECT_TRUE(std::isinf(sc.limits.u_max));
  EXPECT_EQ(sc.limits.v_max, 2.0);
  parse_hub(rd, root, sc);
  EXPECT_EQ(sc.hub_period, 0.2);
  parse_physics(rd, root, sc);
  EXPECT_EQ(sc.dt, 0.02);
  EXPECT_EQ(sc.physics.values.at("gain").value, 3.0);
  EXPECT_EQ(sc.physics.values.count("dt"), 0u);
  parse_dynamics(rd, root, sc);
  EXPECT_EQ(sc.dynamics, "ideal");
  EXPECT_EQ(sc.dynamics_line, 5);
  EXPECT_EQ(sc.dynamics_col, 11);
  PlannerCatalog planners;
  planners.planners.push_back({"astar", {}});
  parse_planner(rd, root, planners, sc);
  EXPECT_EQ(sc.planner.name, "astar");
  EXPECT_EQ(sc.planner.common.values.at("replan_after").value, 4.0);
  EXPECT_EQ(sc.planner.blocks.at("astar").values.at("k").value, 1.0);
  parse_run(rd, root, sc);
  EXPECT_EQ(sc.seed, 7u);
  EXPECT_EQ(sc.duration, 33.0);
  parse_monitor(rd, root, sc);
  EXPECT_EQ(sc.monitor.stall_after, 5.0);
  EXPECT_EQ(sc.monitor.timeline_period, 2.0);
  parse_outputs(rd, root, sc);
  EXPECT_EQ(sc.json_out, "o.json");
}

TEST(ScenarioSections, HubPeriodMustBeAWholeNumberOfSteps) {
  const YAML::Node root = load_yaml("hub: {period: 0.25}\nphysics: {dt: 0.1}\n", "f.yaml");
  const YamlReader rd("f.yaml", {});
  Scenario sc;
  parse_hub(rd, root, sc);
  try {
    parse_physics(rd, root, sc);
    FAIL() << "0.25 s over 0.1 s steps accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1) << e.what();
    EXPECT_NE(std::string(e.what()).find("whole multiple"), std::string::npos) << e.what();
  }
}

}  // namespace hw
