// The one-cell passages of a bounded floor and their admission rule (planning/passage_rule.*), alone and in the
// plans of AHA and WHCA* (`passage_rule`).
#include "planning/passage_rule.hpp"

#include <gtest/gtest.h>

#include "planning/aha_planner.hpp"
#include "planning/whca_planner.hpp"

namespace hw {
namespace {

// A bounded 5 x (4 + wall) floor whose rows 2 .. 1 + wall are blocked except column 2: one passage run of `wall`
// cells between two 5-wide bands.
Grid wall_floor(int wall) {
  const int h = 4 + wall;
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(5 * h), 0);
  for (int j = 2; j < 2 + wall; ++j)
    for (int i = 0; i < 5; ++i)
      if (i != 2) blocked[static_cast<std::size_t>(j * 5 + i)] = 1;
  return Grid(5, h, false, blocked);
}

Limits unit_limits() {
  Limits lim;
  lim.unit_time = true;
  return lim;
}

// A move of vehicle 0 into `to` from `from` that reaches the centre of `to` t0 s after now = 0.
StepQuery move(const Grid& g, Cell from, Cell to, Decision d, double t0) {
  StepQuery q;
  q.from = g.index(from);
  q.to = g.index(to);
  q.d = d;
  q.t0 = q.t_next = t0;
  q.t1 = t0 + 1.0;
  q.t_from = t0 - 1.0;
  return q;
}

// First time trajectory `tr` reaches `c`, s (-1 if never).
double first_at(const Trajectory& tr, Cell c) {
  for (const TrajStep& s : tr.steps)
    if (s.s.cell == c) return s.t;
  return -1.0;
}

}  // namespace

TEST(PassageMap, FindsTheRunsOfOneCellPassagesAndNoneOnATorus) {
  const Grid one = wall_floor(1);
  const PassageMap m1(one);
  ASSERT_EQ(m1.runs(), 1);
  ASSERT_EQ(m1.cells(0).size(), 1u);
  EXPECT_EQ(m1.cells(0)[0], one.index({2, 2}));
  EXPECT_EQ(m1.run(one.index({2, 2})), 0);
  EXPECT_EQ(m1.run(one.index({2, 1})), -1);  // four free neighbours
  EXPECT_EQ(m1.run(one.index({0, 0})), -1);  // a corner: N and E only, not one axis
  EXPECT_EQ(m1.run(one.index({0, 1})), -1);  // S and E
  const Grid two = wall_floor(2);
  const PassageMap m2(two);
  ASSERT_EQ(m2.runs(), 1);
  ASSERT_EQ(m2.cells(0).size(), 2u);
  EXPECT_EQ(m2.cells(0)[0], two.index({2, 2}));
  EXPECT_EQ(m2.cells(0)[1], two.index({2, 3}));
  // A one-wide row (E and W free only) is a horizontal run.
  const Grid row(6, 1, false, {});
  const PassageMap m3(row);
  ASSERT_EQ(m3.runs(), 1);
  EXPECT_EQ(m3.cells(0).size(), 4u);  // the end cells have one neighbour each
  EXPECT_EQ(PassageMap(Grid(6, true)).runs(), 0);
  // An open 3 x 3 floor: the middles of its sides have three free neighbours (two on one axis), no passage.
  EXPECT_EQ(PassageMap(Grid(3, 3, false, {})).runs(), 0);
}

TEST(PassageRule, AMoveIntoAPassageConflictsOnlyWithUseInTheOppositeDirection) {
  const Grid g = wall_floor(1);
  const Limits lim = unit_limits();
  const PassageMap pm(g);
  Hub hub(g, 3);
  // Vehicle 1 comes south through the passage: [2,3] at t = 1, [2,2] at 2, [2,1] at 3, [2,0] at 4.
  hub.publish(1, make_trajectory(g, {{2, 4}, Orient::V}, 0.0, std::vector<Decision>(4, Decision::S), {}, lim));
  const StepQuery north = move(g, {2, 1}, {2, 2}, Decision::N, 0.5);
  EXPECT_TRUE(passage_conflict(hub, pm, lim, 3.0, 20.0, 0, 0.0, north));
  EXPECT_FALSE(passage_conflict(hub, pm, lim, 3.0, 20.0, 1, 0.0, north));    // its own trajectory
  EXPECT_FALSE(passage_conflict(hub, pm, lim, 3.0, 0.25, 0, 0.0, north));    // beyond the horizon
  EXPECT_FALSE(passage_conflict(hub, pm, lim, 3.0, 20.0, 0, 0.0, move(g, {2, 1}, {2, 2}, Decision::N, 10.0)));  // gone
  // Window: entering at t0 = -4.5 (relative to now = 0 here, i.e. earlier) the run is crossed by -3.5; vehicle 1
  // enters the far cell at 1: a window of 3 s does not reach it, one of 6 s does.
  const StepQuery early = move(g, {2, 1}, {2, 2}, Decision::N, -4.5);
  EXPECT_FALSE(passage_conflict(hub, pm, lim, 3.0, 20.0, 0, 0.0, early));
  EXPECT_TRUE(passage_conflict(hub, pm, lim, 6.0, 20.0, 0, 0.0, early));
  // Vehicle 2 goes north through it as vehicle 0 would: following is allowed.
  Hub same(g, 3);
  same.publish(2, make_trajectory(g, {{2, 0}, Orient::V}, 0.0, std::vector<Decision>(4, Decision::N), {}, lim));
  EXPECT_FALSE(passage_conflict(same, pm, lim, 3.0, 20.0, 0, 0.0, north));
  // Moves that do not enter the run from outside, and steps that are no moves, never conflict.
  EXPECT_FALSE(passage_conflict(hub, pm, lim, 3.0, 20.0, 0, 0.0, move(g, {1, 1}, {2, 1}, Decision::E, 0.5)));
  StepQuery wait = north;
  wait.from = wait.to = g.index({2, 2});
  wait.d = Decision::Wait;
  EXPECT_FALSE(passage_conflict(hub, pm, lim, 3.0, 20.0, 0, 0.0, wait));
  const Grid g2 = wall_floor(2);
  const PassageMap pm2(g2);
  Hub hub2(g2, 2);
  hub2.publish(1, make_trajectory(g2, {{2, 5}, Orient::V}, 0.0, std::vector<Decision>(5, Decision::S), {}, lim));
  EXPECT_TRUE(passage_conflict(hub2, pm2, lim, 3.0, 20.0, 0, 0.0, move(g2, {2, 1}, {2, 2}, Decision::N, 0.5)));
  EXPECT_FALSE(passage_conflict(hub2, pm2, lim, 3.0, 20.0, 0, 0.0, move(g2, {2, 2}, {2, 3}, Decision::N, 0.5)));
}

TEST(PassageRule, AhaAndWhcaWaitUntilTheOncomingVehicleHasPassedWhenTheRuleIsOn) {
  const Grid g = wall_floor(1);
  Hub hub(g, 2);
  PlanRequest req;
  req.vehicle = 0;
  req.start = {{3, 1}, Orient::H};
  req.goal = {2, 4};
  req.limits = unit_limits();
  // Vehicle 1 waits 6 s in [0,3], drives east to [2,3] (t = 8), turns, goes south through the passage ([2,2] at
  // 10, [2,1] at 11), turns and leaves west to [0,1].
  const std::vector<Decision> d1 = {Decision::Wait, Decision::E, Decision::E, Decision::Rot, Decision::S,
                                    Decision::S, Decision::Rot, Decision::W, Decision::W};
  const Trajectory theirs = make_trajectory(g, {{0, 3}, Orient::H}, 0.0, d1, {6.0}, req.limits);
  hub.publish(1, theirs);
  const double they_leave = first_at(theirs, {2, 1});  // vehicle 1 has left the passage
  ASSERT_GT(they_leave, 10.0);
  AhaParams a;
  WhcaParams w;
  for (double rule : {0.0, 8.0}) {
    a.passage_rule = w.passage_rule = rule;
    AhaPlanner aha{a};
    WhcaPlanner whca{w};
    for (Planner* p : {static_cast<Planner*>(&aha), static_cast<Planner*>(&whca)}) {
      SCOPED_TRACE(std::string(p->name()) + " passage_rule " + std::to_string(rule));
      const PlanResult r = p->plan(req, hub);
      ASSERT_TRUE(r.found);
      const double enter = first_at(r.trajectory, {2, 2});
      ASSERT_GT(enter, 0.0);
      if (rule == 0.0) EXPECT_LT(enter, 4.0);  // straight through, 6 s ahead of vehicle 1
      else EXPECT_GT(enter, they_leave);       // after it has come through
    }
  }
}

}  // namespace hw
