// The planner registry (planning/planner_factory.*): the catalog handed to the scenario loader lists every
// planner the factory makes, with the parameters make_planner accepts.
#include "planning/planner_factory.hpp"

#include <gtest/gtest.h>

#include <string>

#include "src/core/hub.hpp"
#include "src/core/scenario.hpp"

namespace hw {

TEST(PlannerFactory, CatalogListsEveryPlannerWithItsParameters) {
  const PlannerCatalog& c = planner_catalog();
  ASSERT_EQ(c.planners.size(), planner_names().size());
  for (std::size_t k = 0; k < c.planners.size(); ++k) {
    const PlannerInfo& p = c.planners[k];
    EXPECT_EQ(p.name, planner_names()[k]);
    const std::vector<ParamSpec> specs = planner_specs(p.name);
    ASSERT_EQ(p.params.size(), specs.size()) << p.name;
    for (std::size_t s = 0; s < specs.size(); ++s) EXPECT_EQ(std::string(p.params[s].key), specs[s].key) << p.name;
  }
  ASSERT_NE(c.find("aha"), nullptr);
  bool has_delta_h = false;
  for (const ParamSpec& s : c.find("aha")->params) has_delta_h = has_delta_h || std::string(s.key) == "delta_h";
  EXPECT_TRUE(has_delta_h);
}

TEST(PlannerFactory, AhaLaneCostFromTheScenarioPricesTheLanesFhaWouldUse) {
  // On a 10x10 torus FHA's lanes are the paper's parity lanes: row 3 runs W. With planner.aha.lane_cost the
  // planner made from the scenario goes W round the torus from [2, 3] to [6, 3]; without it, 4 cells E.
  auto first_move = [](const std::string& extra) {
    const Scenario sc = parse_scenario("grid: {size: 10}\nvehicles: {count: 1}\nplanner: {name: aha" + extra + "}\n",
                                       "<test>", planner_catalog());
    PlannerOptions opt;
    auto planner = make_planner(sc, opt);
    const Grid g = sc.make_grid();
    Hub hub(g, 1);
    PlanRequest r;
    r.vehicle = 0;
    r.start = {{2, 3}, Orient::H};
    r.goal = {6, 3};
    const PlanResult res = planner->plan(r, hub);
    EXPECT_TRUE(res.found);
    return res.trajectory.steps.empty() ? Decision::Wait : res.trajectory.steps.front().d;
  };
  EXPECT_EQ(first_move(""), Decision::E);
  EXPECT_EQ(first_move(", aha: {lane_cost: 10}"), Decision::W);
  EXPECT_EQ(first_move(", aha: {lane_cost: 10, lane_cost_rows: 0}"), Decision::E);  // rows two-way
  EXPECT_EQ(first_move(", aha: {lane_cost_rows: 10}"), Decision::W);                  // rows only
}

TEST(PlannerFactory, StallPriorityCapComesFromThePlannersBlock) {
  auto options = [](const std::string& planner) {
    const Scenario sc = parse_scenario("grid: {size: 10}\nvehicles: {count: 1}\nplanner: " + planner + "\n", "<test>",
                                       planner_catalog());
    PlannerOptions opt;
    make_planner(sc, opt);
    return opt;
  };
  EXPECT_EQ(options("{name: aha}").priority_max, kDefaultPriorityMax);
  EXPECT_EQ(options("{name: aha, aha: {priority_max: 2}}").priority_max, 2);
  EXPECT_EQ(options("{name: whca, whca: {priority_max: 3}}").priority_max, 3);
  EXPECT_EQ(options("{name: whca, aha: {priority_max: 2}}").priority_max, kDefaultPriorityMax);  // not its block
}

}  // namespace hw
