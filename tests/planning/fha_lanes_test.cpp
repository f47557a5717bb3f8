// FHA's lanes on floors with obstacles (planning/fha_lanes.*): the aisle rule on the Kiva floor, the reachability
// check, the fall-backs, the located error for a floor no one-way layout serves, and the paper's lanes kept on
// obstacle-free grids.
#include <gtest/gtest.h>

#include "planning/fha_lanes.hpp"
#include "planning/planner_factory.hpp"
#include "planning/rba_planner.hpp"
#include "src/core/input_error.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

Scenario kiva() {
  return load_scenario(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/warehouse/kiva_33x46.yaml", planner_catalog());
}

// 2x2 squares of free cells whose four one-way moves form a directed cycle (four vehicles there lock for good).
// `interior`: only squares away from the outermost rows and columns.
int two_by_two_cycles(const Grid& g, const FhaLanes& l, bool interior = false) {
  int n = 0;
  const int e = interior ? 1 : 0;
  for (int j = e; j + 1 + e < g.height(); ++j)
    for (int i = e; i + 1 + e < g.width(); ++i) {
      const Cell a{i, j}, b{i + 1, j}, c{i + 1, j + 1}, d{i, j + 1};
      if (g.blocked(a) || g.blocked(b) || g.blocked(c) || g.blocked(d)) continue;
      const bool ccw = l.allows(g.index(a), Decision::E) && l.allows(g.index(b), Decision::N) &&
                       l.allows(g.index(c), Decision::W) && l.allows(g.index(d), Decision::S);
      const bool cw = l.allows(g.index(a), Decision::N) && l.allows(g.index(d), Decision::E) &&
                      l.allows(g.index(c), Decision::S) && l.allows(g.index(b), Decision::W);
      n += ccw || cw;
    }
  return n;
}

}  // namespace

TEST(FhaLanes, KivaGetsAisleLanesThatReachEveryEndpoint) {
  const Scenario sc = kiva();
  const Grid g = sc.make_grid();
  const std::optional<LaneRule> rule = choose_lane_rule(g, sc.endpoints);
  ASSERT_TRUE(rule);
  EXPECT_EQ(*rule, LaneRule::Aisles);
  const FhaLanes lanes(g, LaneRule::Aisles);
  EXPECT_FALSE(find_lane_gap(g, lanes, sc.endpoints));
  // Every free cell reaches every free cell, not only the endpoints.
  std::vector<int> free;
  for (int c = 0; c < g.cells(); ++c)
    if (!g.blocked(g.cell(c))) free.push_back(c);
  EXPECT_FALSE(find_lane_gap(g, lanes, free));
  // The aisle with its endpoint rows runs one way (rows 3, 4, 5: the second band, W); the first band E.
  for (int j : {3, 4, 5}) {
    EXPECT_TRUE(lanes.allows(g.index({10, j}), Decision::W)) << j;
    EXPECT_FALSE(lanes.allows(g.index({10, j}), Decision::E)) << j;
  }
  EXPECT_TRUE(lanes.allows(g.index({10, 1}), Decision::E));
  // Nine aisle bands: alternating from both ends, so the top one (rows 31, 32) runs W, against the bottom one, and
  // the two in the middle (rows 15-17 and 19-21) share a direction.
  EXPECT_TRUE(lanes.allows(g.index({10, 32}), Decision::W));
  EXPECT_FALSE(lanes.allows(g.index({10, 32}), Decision::E));
  EXPECT_EQ(lanes.allows(g.index({10, 16}), Decision::E), lanes.allows(g.index({10, 20}), Decision::E));
  // The parity lanes lock 2x2 squares all over the floor; the aisle lanes nowhere.
  EXPECT_GT(two_by_two_cycles(g, FhaLanes(g, LaneRule::Parity)), 100);
  EXPECT_EQ(two_by_two_cycles(g, lanes), 0);
  EXPECT_EQ(two_by_two_cycles(g, FhaLanes(g, LaneRule::AislesRing), true), 0);  // the two-way ring's squares aside
}

TEST(FhaLanes, CrossAislesAlternateLinkByLink) {
  const Scenario sc = kiva();
  const Grid g = sc.make_grid();
  const FhaLanes lanes(g, LaneRule::Aisles);
  // Cross-aisle columns 17 (band 0) and 28 (band 1); the gap between row bands k and k+1 is row 4k+2.
  for (int k = 0; k < 8; ++k) {
    const bool n17 = (k + 0) % 2 != 0, n28 = (k + 1) % 2 != 0;
    EXPECT_EQ(lanes.allows(g.index({17, 4 * k + 2}), Decision::N), n17) << k;
    EXPECT_EQ(lanes.allows(g.index({17, 4 * k + 2}), Decision::S), !n17) << k;
    EXPECT_EQ(lanes.allows(g.index({28, 4 * k + 2}), Decision::N), n28) << k;
  }
  // A shelf row crossing an open area (the home-station sides) has no horizontal move there.
  EXPECT_FALSE(lanes.allows(g.index({2, 2}), Decision::E));
  EXPECT_FALSE(lanes.allows(g.index({2, 2}), Decision::W));
}

TEST(FhaLanes, ObstacleFreeGridsKeepThePaperLanes) {
  for (const bool wrap : {true, false}) {
    const Grid g(12, wrap);
    ASSERT_EQ(choose_lane_rule(g, std::vector<int>{0}), LaneRule::Parity);
    const FhaLanes lanes(g, LaneRule::Parity);
    for (int c = 0; c < g.cells(); ++c)
      for (Decision d : {Decision::N, Decision::S, Decision::E, Decision::W, Decision::Rot, Decision::Wait})
        EXPECT_EQ(lanes.allows(c, d), lane_allows(g, c, d)) << c;
  }
  // On a bounded rectangle the ring is the outermost rows (top and bottom) and columns.
  const Grid r(8, 5, false, {});
  EXPECT_TRUE(lane_allows(r, r.index({3, 4}), Decision::E));
  EXPECT_TRUE(lane_allows(r, r.index({3, 4}), Decision::W));
}

namespace {

// A 7x6 bounded floor with a one-cell pocket at [3, 3] (obstacles at [2, 3], [4, 3], [3, 4]), open only to
// [3, 2], away from the outer ring: a one-way lane can lead into it or out of it, not both.
std::vector<std::uint8_t> pocket_cells() {
  std::vector<std::uint8_t> blocked(42, 0);
  for (const Cell c : {Cell{2, 3}, Cell{4, 3}, Cell{3, 4}}) blocked[static_cast<std::size_t>(c.j * 7 + c.i)] = 1;
  return blocked;
}
Grid pocket_floor() { return Grid(7, 6, false, pocket_cells()); }

}  // namespace

TEST(FhaLanes, APocketNoLaneLayoutServesIsFound) {
  const Grid g = pocket_floor();
  std::vector<int> targets;
  for (int c = 0; c < g.cells(); ++c)
    if (!g.blocked(g.cell(c))) targets.push_back(c);
  for (LaneRule r : {LaneRule::Aisles, LaneRule::AislesRing, LaneRule::Parity})
    EXPECT_TRUE(find_lane_gap(g, FhaLanes(g, r), targets)) << lane_rule_name(r);
  LaneGap gap;
  EXPECT_FALSE(choose_lane_rule(g, targets, &gap));
  ASSERT_GE(gap.from, 0);
  ASSERT_GE(gap.target, 0);
  EXPECT_FALSE(g.blocked(g.cell(gap.from)));
  EXPECT_FALSE(g.blocked(g.cell(gap.target)));
}

TEST(FhaLanes, MakePlannerReportsTheFloorAtThePlannerName) {
  Scenario sc;
  sc.file = "floor.yaml";
  sc.grid_size = 7;
  sc.grid_height = 6;
  sc.wrap = false;
  sc.blocked = pocket_cells();
  sc.planner.name = "fha";
  sc.planner.line = 3;
  sc.planner.col = 16;
  PlannerOptions o;
  try {
    make_planner(sc, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("one-way"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be reached from free cell ["), std::string::npos) << e.what();
  }
}

TEST(FhaPlanner, KivaPathsKeepToTheAisleLanes) {
  const Scenario sc = kiva();
  const Grid g = sc.make_grid();
  const FhaLanes lanes(g, LaneRule::AislesRing);
  Hub hub(g, 1);
  RbaPlanner fha(4.0, 3.0, LaneRule::AislesRing);
  Rng rng(5);
  int checked = 0;
  for (int k = 0; k < 60; ++k) {
    PlanRequest req;
    req.vehicle = 0;
    req.start = {g.cell(sc.endpoints[rng.below(sc.endpoints.size())]), Orient::H};
    req.goal = g.cell(sc.endpoints[rng.below(sc.endpoints.size())]);
    if (req.goal == req.start.cell) continue;
    const PlanResult r = fha.plan(req, hub);
    ASSERT_TRUE(r.found);
    for (std::size_t s = 0; s + 1 < r.trajectory.steps.size(); ++s)
      ASSERT_TRUE(lanes.allows(g.index(r.trajectory.steps[s].s.cell), r.trajectory.steps[s].d)) << k << " " << s;
    EXPECT_EQ(r.trajectory.steps.back().s.cell, req.goal);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

}  // namespace hw
