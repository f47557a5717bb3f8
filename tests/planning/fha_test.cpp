// FHA: one-way lanes by parity, the odd-L error on a torus, and RBA's reservation penalty.
#include <gtest/gtest.h>

#include "planning/fha_lanes.hpp"
#include "planning/planner_factory.hpp"
#include "planning/rba_planner.hpp"
#include "src/core/input_error.hpp"
#include "src/core/rng.hpp"

namespace hw {

TEST(FhaLanes, DirectionsAlternateByParity) {
  const Grid g(8, true);
  EXPECT_TRUE(lane_allows(g, g.index({3, 2}), Decision::E));
  EXPECT_FALSE(lane_allows(g, g.index({3, 2}), Decision::W));
  EXPECT_TRUE(lane_allows(g, g.index({3, 3}), Decision::W));
  EXPECT_TRUE(lane_allows(g, g.index({2, 5}), Decision::N));
  EXPECT_TRUE(lane_allows(g, g.index({3, 5}), Decision::S));
  EXPECT_FALSE(lane_allows(g, g.index({3, 5}), Decision::N));
  EXPECT_TRUE(lane_allows(g, g.index({3, 5}), Decision::Rot));
}

TEST(FhaPlanner, PathsKeepToTheLanesAndReachEveryTarget) {
  const Grid g(10, true);
  Hub hub(g, 1);
  RbaPlanner fha(4.0, 3.0, true);
  Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    PlanRequest req;
    req.vehicle = 0;
    req.start = {g.cell(static_cast<int>(rng.below(g.cells()))), rng.below(2) ? Orient::V : Orient::H};
    req.goal = g.cell(static_cast<int>(rng.below(g.cells())));
    const PlanResult r = fha.plan(req, hub);
    ASSERT_TRUE(r.found);
    for (std::size_t s = 0; s + 1 < r.trajectory.steps.size(); ++s)
      EXPECT_TRUE(lane_allows(g, g.index(r.trajectory.steps[s].s.cell), r.trajectory.steps[s].d));
    EXPECT_EQ(r.trajectory.steps.back().s.cell, req.goal);
  }
}

TEST(FhaPlanner, OddTorusIsALocatedInputError) {
  Scenario sc;
  sc.file = "x.yaml";
  sc.grid_size = 9;
  sc.wrap = true;
  sc.planner.name = "fha";
  sc.planner.line = 4;
  sc.planner.col = 9;
  PlannerOptions o;
  try {
    make_planner(sc, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
  sc.grid_size = 10;
  EXPECT_NO_THROW(make_planner(sc, o));
}

TEST(RbaPlanner, AvoidsNearbyReservedCellsOnly) {
  const Grid g(20, true);
  PlanRequest req;
  req.vehicle = 0;
  req.start = {{3, 2}, Orient::H};
  req.goal = {9, 2};  // 6 cells east (14 west)
  RbaPlanner rba(6.0, 3.0, false);
  auto turns = [&](int reserved_cell) {
    Hub hub(g, 2);
    hub.request(1, std::span<const int>(&reserved_cell, 1));
    const PlanResult r = rba.plan(req, hub);
    EXPECT_TRUE(r.found);
    int n = 0;
    for (const TrajStep& s : r.trajectory.steps) n += s.d == Decision::Rot;
    return n;
  };
  EXPECT_GT(turns(g.index({5, 2})), 0);   // 2 cells ahead, within e-hat = 3: goes round it
  EXPECT_EQ(turns(g.index({8, 2})), 0);   // 5 cells ahead: ignored, straight through
}

TEST(PlannerFactory, EveryPlannerIsKnownAndParametersAreChecked) {
  for (const std::string& n : planner_names()) {
    Scenario sc;
    sc.planner.name = n;
    PlannerOptions o;
    auto p = make_planner(sc, o);
    ASSERT_TRUE(p) << n;
    EXPECT_EQ(p->name(), n);
  }
  Scenario sc;
  sc.planner.name = "aha";
  sc.planner.blocks["aha"].values["delta_x"] = {1.0, 3, 5};
  PlannerOptions o;
  EXPECT_THROW(make_planner(sc, o), InputError);
  sc.planner.blocks["aha"].values.clear();
  sc.planner.blocks["aha"].values["delta_h"] = {-1.0, 3, 5};
  EXPECT_THROW(make_planner(sc, o), InputError);
}

}  // namespace hw
