// Scenario loading: valid files, every class of bad input located by line and column, and --set overrides.
#include "src/core/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "planning/planner_factory.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

/// Parses text that must fail; returns the error (line/col checked by the caller).
InputError fails(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    parse_scenario(yaml, "bad.yaml", planner_catalog(), o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return InputError("", 0, 0, "");
}

void expect_error(const std::string& yaml, int line, int col, const std::string& words) {
  const InputError e = fails(yaml);
  EXPECT_EQ(e.file(), "bad.yaml") << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  if (col > 0) {
    EXPECT_EQ(e.col(), col) << e.what();
  }
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line only: " << e.what();
  const std::string prefix = "bad.yaml:" + std::to_string(line) + ":";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
}

}  // namespace

TEST(Scenario, ReadsEveryKey) {
  const Scenario sc = parse_scenario(R"(
grid: {size: 12, wrap: false}
vehicles:
  list:
    - {start: [1, 2], heading: V, targets: [[3, 4], [5, 6]]}
    - {start: [2, 2]}
  footprint: {length: 0.6, width: 0.4}
limits: {v_max: 2, u_max: 1.5, omega_max: 3, alpha_max: 4}
hub: {period: 0.2}
physics: {dt: 0.02}
dynamics: ideal
planner: {name: astar, replan_after: 4, astar: {}}
seed: 7
duration: 33
outputs: {json: out.json}
)",
                                     "ok.yaml", planner_catalog());
  EXPECT_EQ(sc.grid_size, 12);
  EXPECT_FALSE(sc.wrap);
  ASSERT_EQ(sc.vehicle_count, 2);
  EXPECT_EQ(sc.vehicles[0].heading, Orient::V);
  ASSERT_EQ(sc.vehicles[0].targets.size(), 2u);
  EXPECT_EQ(sc.vehicles[0].targets[1], (Cell{5, 6}));
  EXPECT_FALSE(sc.vehicles[0].random_targets);
  EXPECT_TRUE(sc.vehicles[1].random_targets);
  EXPECT_DOUBLE_EQ(sc.footprint.length, 0.6);
  EXPECT_DOUBLE_EQ(sc.limits.v_max, 2.0);
  EXPECT_DOUBLE_EQ(sc.limits.alpha_max, 4.0);
  EXPECT_DOUBLE_EQ(sc.hub_period, 0.2);
  EXPECT_DOUBLE_EQ(sc.dt, 0.02);
  EXPECT_EQ(sc.seed, 7u);
  EXPECT_DOUBLE_EQ(sc.duration, 33.0);
  EXPECT_EQ(sc.json_out, "out.json");
  EXPECT_DOUBLE_EQ(sc.planner.common.values.at("replan_after").value, 4.0);
  EXPECT_EQ(sc.planner.common.values.at("replan_after").line, 12);
}

TEST(Scenario, OverridesReplaceAndAddKeys) {
  const Scenario sc = parse_scenario("grid: {size: 10}\nvehicles: {count: 5}\n", "o.yaml", planner_catalog(),
                                     {{"vehicles.count", "9"}, {"planner.name", "rba"}, {"limits.v_max", "3"}});
  EXPECT_EQ(sc.vehicle_count, 9);
  EXPECT_EQ(sc.planner.name, "rba");
  EXPECT_DOUBLE_EQ(sc.limits.v_max, 3.0);
  EXPECT_THROW(parse_scenario("grid: {size: 10}\nvehicles: {count: 5}\n", "o.yaml", planner_catalog(), {{"grid.size.x", "1"}}),
               InputError);
  EXPECT_THROW(parse_override("novalue"), InputError);
  EXPECT_EQ(parse_override("a.b=c=d").value, "c=d");
}

TEST(Scenario, SyntaxErrorNamesLineAndColumn) {
  expect_error("grid: {size: 10}\nvehicles: [count: 5\n", 3, 0, "syntax");
  expect_error("grid:\n  size: 10\n   wrap: true\n", 3, 0, "syntax");
}

TEST(Scenario, WrongTypes) {
  expect_error("grid: {size: ten}\nvehicles: {count: 5}\n", 1, 14, "grid.size");
  expect_error("grid: {size: 10, wrap: maybe}\nvehicles: {count: 5}\n", 1, 24, "grid.wrap");
  expect_error("grid: {size: 10}\nvehicles: {count: 2.5}\n", 2, 19, "integer");
  expect_error("grid: [10]\nvehicles: {count: 5}\n", 1, 7, "map");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nlimits: {v_max: .nan}\n", 3, 17, "finite");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nduration: .inf\n", 3, 11, "finite");
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {start: [1, 1], heading: D}\n", 4, 32, "H or V");
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {start: 3}\n", 4, 15, "[i, j]");
}

TEST(Scenario, MissingRequiredKeys) {
  expect_error("vehicles: {count: 5}\n", 1, 1, "'grid'");
  expect_error("grid: {size: 10}\n", 1, 1, "'vehicles'");
  expect_error("grid: {wrap: true}\nvehicles: {count: 5}\n", 1, 7, "grid.size");
  expect_error("grid: {size: 10}\nvehicles: {footprint: {length: 0.5}}\n", 2, 11, "vehicles.count");
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {heading: H}\n", 4, 7, "start");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nplanner: {replan_after: 3}\n", 3, 10, "planner.name");
}

TEST(Scenario, UnknownKeys) {
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nplaner: astar\n", 3, 1, "unknown key 'planer'");
  expect_error("grid: {size: 10, warp: true}\nvehicles: {count: 5}\n", 1, 18, "unknown key 'warp'");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nlimits: {vmax: 1}\n", 3, 10, "unknown key 'vmax'");
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {start: [1, 1], colour: red}\n", 4, 23,
               "unknown key 'colour'");
}

TEST(Scenario, NonPositiveAndAbsurdSizes) {
  expect_error("grid: {size: 0}\nvehicles: {count: 5}\n", 1, 14, "grid.size");
  expect_error("grid: {size: -4}\nvehicles: {count: 5}\n", 1, 14, "grid.size");
  expect_error("grid: {size: 10}\nvehicles: {count: 0}\n", 2, 19, "at least 1");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nlimits: {u_max: 0}\n", 3, 17, "positive");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nduration: -1\n", 3, 11, "positive");
  expect_error("grid: {size: 10}\nvehicles: {count: 5}\nhub: {period: 0.015}\n", 3, 6, "multiple");
  expect_error("grid: {size: 10}\nvehicles: {count: 5, footprint: {length: 0.9}}\n", 2, 33, "half-diagonal");
}

TEST(Scenario, MoreVehiclesThanCells) {
  expect_error("grid: {size: 10}\nvehicles: {count: 101}\n", 2, 19, "more than the 100 free cells");
  expect_error("grid: {size: 10}\nvehicles: {count: 1000000000}\n", 2, 19, "more than");
}

TEST(Scenario, TwoVehiclesOnOneStartCell) {
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {start: [1, 1]}\n    - {start: [1, 1]}\n", 5, 15,
               "two vehicles start on cell [1, 1]");
}

TEST(Scenario, StartOrTargetOutsideTheGrid) {
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {start: [10, 1]}\n", 4, 15, "outside the 10x10");
  expect_error("grid: {size: 10}\nvehicles:\n  list:\n    - {start: [1, 1], targets: [[2, 2], [3, -1]]}\n", 4, 41,
               "outside");
}

TEST(Scenario, EmptyAndNonMapDocuments) {
  expect_error("", 1, 1, "empty");
  expect_error("# only a comment\n", 1, 1, "empty");
  expect_error("- just\n- a list\n", 1, 1, "map");
  expect_error("just a string", 1, 1, "map");
}

}  // namespace hw
