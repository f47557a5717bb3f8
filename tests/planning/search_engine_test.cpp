// The shared A* engine: plain and time-augmented searches, the heuristic, pruning and the search bound.
#include "planning/search_engine.hpp"

#include <gtest/gtest.h>

#include "src/core/rng.hpp"

namespace hw {
namespace {

struct Free {
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery&) const { return 0.0; }
};

// Penalises entering one cell heavily.
struct AvoidCell {
  int cell;
  double cost;
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery& q) const { return is_move(q.d) && q.to == cell ? cost : 0.0; }
};

SearchResult run(const Grid& g, DiscreteState s, Cell goal, bool timed, long bound = -1) {
  SearchEngine e;
  SearchSpec spec;
  spec.start = s;
  spec.goal = goal;
  spec.timed = timed;
  spec.max_expansions = bound;
  SearchResult r;
  e.search(g, Limits{}, spec, Free{}, r);
  return r;
}

}  // namespace

TEST(SearchEngine, PlainCostIsCellsPlusTurns) {
  const Grid g(20, true);
  EXPECT_DOUBLE_EQ(run(g, {{2, 2}, Orient::H}, {7, 2}, false).cost, 5.0);      // straight
  EXPECT_DOUBLE_EQ(run(g, {{2, 2}, Orient::H}, {7, 5}, false).cost, 9.0);      // 8 cells and one turn
  EXPECT_DOUBLE_EQ(run(g, {{2, 2}, Orient::V}, {7, 2}, false).cost, 6.0);      // turn first
  EXPECT_DOUBLE_EQ(run(g, {{1, 1}, Orient::H}, {18, 1}, false).cost, 3.0);     // across the seam
}

TEST(SearchEngine, TimedCostFollowsTheTimingModelAndMatchesTheTrajectory) {
  const Grid g(20, true);
  const Limits lim;
  for (Cell goal : {Cell{7, 2}, Cell{7, 5}, Cell{2, 9}, Cell{15, 17}}) {
    const SearchResult r = run(g, {{2, 2}, Orient::H}, goal, true);
    ASSERT_TRUE(r.found);
    const Trajectory tr = make_trajectory(g, {{2, 2}, Orient::H}, 0.0, r.decisions, r.waits, lim);
    EXPECT_NEAR(tr.arrival(), r.cost, 1e-6) << goal.i << "," << goal.j;
  }
  // 5 cells rest to rest: 6 s; 5 cells, a turn, 3 cells: (5 + 1) + 1 + (3 + 1) = 11 s.
  EXPECT_NEAR(run(g, {{2, 2}, Orient::H}, {7, 2}, true).cost, 6.0, 1e-9);
  EXPECT_NEAR(run(g, {{2, 2}, Orient::H}, {7, 5}, true).cost, 11.0, 1e-9);
}

TEST(SearchEngine, HeuristicNeverExceedsTheTrueCost) {
  const Grid g(12, true);
  const Limits lim;
  Rng rng(7);
  for (int k = 0; k < 200; ++k) {
    const DiscreteState s{g.cell(static_cast<int>(rng.below(g.cells()))), rng.below(2) ? Orient::V : Orient::H};
    const Cell goal = g.cell(static_cast<int>(rng.below(g.cells())));
    const SearchResult r = run(g, s, goal, false);
    ASSERT_TRUE(r.found);
    EXPECT_LE(grid_heuristic(g, lim, s, goal), r.cost + 1e-9);
  }
}

TEST(SearchEngine, PenaltyMakesItGoRound) {
  const Grid g(20, true);
  SearchEngine e;
  SearchSpec spec;
  spec.start = {{2, 2}, Orient::H};
  spec.goal = {7, 2};
  SearchResult r;
  e.search(g, Limits{}, spec, AvoidCell{g.index({4, 2}), 100.0}, r);
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.cost, 5.0 + 2.0 + 3.0);  // two extra cells, three turns (the last orientation is free)
  e.search(g, Limits{}, spec, AvoidCell{g.index({4, 2}), 1.0}, r);
  EXPECT_DOUBLE_EQ(r.cost, 6.0);  // a cheap penalty is paid instead
}

TEST(SearchEngine, BoundStopsTheSearchWithoutAPath) {
  const Grid g(50, true);
  const SearchResult r = run(g, {{0, 0}, Orient::H}, {25, 25}, true, 10);
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.expanded, 10);
  EXPECT_TRUE(r.decisions.empty());
}

TEST(SearchEngine, ReusedEngineGivesTheSameAnswers) {
  const Grid g(20, true);
  SearchEngine e;
  SearchSpec spec;
  spec.start = {{3, 4}, Orient::V};
  spec.goal = {11, 13};
  spec.timed = true;
  SearchResult a, b;
  e.search(g, Limits{}, spec, Free{}, a);
  for (int k = 0; k < 5; ++k) e.search(g, Limits{}, SearchSpec{}, Free{}, b);  // other searches in between
  e.search(g, Limits{}, spec, Free{}, b);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
}

}  // namespace hw
