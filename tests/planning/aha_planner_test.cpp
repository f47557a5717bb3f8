// AHA: encounter classification and its reaction to published trajectories through the space-time index.
#include "planning/aha_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "planning/encounter.hpp"
#include "planning/plan_builder.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

bool has(const Trajectory& tr, Decision d) {
  return std::any_of(tr.steps.begin(), tr.steps.end(), [d](const TrajStep& s) { return s.d == d; });
}

bool leaves_row(const Trajectory& tr, int row) {
  return std::any_of(tr.steps.begin(), tr.steps.end(), [row](const TrajStep& s) { return s.s.cell.j != row; });
}

Trajectory straight(const Grid& g, DiscreteState s, Decision d, int n, double t0) {
  return make_trajectory(g, s, t0, std::vector<Decision>(n, d), {}, Limits{});
}

// Steps of tr that move against the lanes.
int moves_against(const Grid& g, const FhaLanes& lanes, const Trajectory& tr) {
  int n = 0;
  for (std::size_t k = 0; k + 1 < tr.steps.size(); ++k) n += !lanes.allows(g.index(tr.steps[k].s.cell), tr.steps[k].d);
  return n;
}

PlanRequest request(int v, DiscreteState s, Cell goal) {
  PlanRequest r;
  r.vehicle = v;
  r.start = s;
  r.goal = goal;
  return r;
}

// AHA's cost policy written the direct way: every step priced by aha_encounter_cost over the cell's whole list.
struct DirectEncounters {
  const Hub& hub;
  const AhaParams& p;
  int self;
  double now;
  double scale;
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery& q) const {
    double c = congestion_cost(hub, q.to, q.d);
    if (scale > 0.0 && q.t_from <= p.horizon)
      c += scale * aha_encounter_cost(hub, p, self, q.from, q.d, q.d_in, now + q.t_from, now + q.t_next);
    return c;
  }
  double final_stay(int cell, Decision d_in, double t) const {
    if (scale <= 0.0 || t > p.horizon) return 0.0;
    return scale * aha_encounter_cost(hub, p, self, cell, Decision::Wait, d_in, now + t, now + t + p.final_hold);
  }
};

}  // namespace

TEST(Encounter, TypesFollowTheTwoDecisions) {
  EXPECT_EQ(classify_encounter(Decision::E, Decision::W), Encounter::HeadToHead);
  EXPECT_EQ(classify_encounter(Decision::N, Decision::S), Encounter::HeadToHead);
  EXPECT_EQ(classify_encounter(Decision::E, Decision::N), Encounter::HeadToSide);
  EXPECT_EQ(classify_encounter(Decision::E, Decision::Wait), Encounter::Block);
  EXPECT_EQ(classify_encounter(Decision::Rot, Decision::S), Encounter::Block);
  EXPECT_EQ(classify_encounter(Decision::Wait, Decision::Rot), Encounter::Block);
  EXPECT_EQ(classify_encounter(Decision::W, Decision::W), Encounter::HeadToBack);
}

TEST(AhaPlanner, DetoursForAHeadOnTrajectoryAndGoesStraightWhenItIsCheap) {
  const Grid g(24, true);
  Hub hub(g, 2);
  hub.publish(1, straight(g, {{12, 8}, Orient::H}, Decision::W, 8, 0.0));  // 12 -> 4 along row 8
  AhaParams p;
  AhaPlanner aha(p);
  const PlanResult r = aha.plan(request(0, {{4, 8}, Orient::H}, {12, 8}), hub);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(leaves_row(r.trajectory, 8));
  p.delta_h = 0.0;
  AhaPlanner cheap(p);
  const PlanResult s = cheap.plan(request(0, {{4, 8}, Orient::H}, {12, 8}), hub);
  ASSERT_TRUE(s.found);
  EXPECT_FALSE(leaves_row(s.trajectory, 8));
  EXPECT_LT(s.trajectory.arrival(), r.trajectory.arrival());
}

TEST(AhaPlanner, LaneCostKeepsToTheLanesWhenTheDetourIsCheaperThanThePenalties) {
  // 10x10 torus, paper lanes: row 3 runs W. From [2, 3] to [6, 3] the shortest way is 4 cells E, against the lane;
  // with lane_cost 10 s per such move, the 6 cells W round the torus (all with the lane) are cheaper.
  const Grid g(10, true);
  Hub hub(g, 1);
  const FhaLanes lanes(g, LaneRule::Parity);
  auto against = [&](const Trajectory& tr) { return moves_against(g, lanes, tr); };
  AhaParams p;
  AhaPlanner plain(p);
  const PlanResult a = plain.plan(request(0, {{2, 3}, Orient::H}, {6, 3}), hub);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(against(a.trajectory), 4);
  p.lane_cost = 10.0;
  AhaPlanner laned(p, LaneRule::Parity);
  const PlanResult b = laned.plan(request(0, {{2, 3}, Orient::H}, {6, 3}), hub);
  ASSERT_TRUE(b.found);
  EXPECT_EQ(against(b.trajectory), 0);
  EXPECT_GT(b.trajectory.arrival(), a.trajectory.arrival());  // the longer way round
  // A small lane cost does not pay for two extra cells (2 s at v-bar = 1): 4 x 0.25 s < 2 s.
  p.lane_cost = 0.25;
  AhaPlanner light(p, LaneRule::Parity);
  const PlanResult c = light.plan(request(0, {{2, 3}, Orient::H}, {6, 3}), hub);
  ASSERT_TRUE(c.found);
  EXPECT_EQ(against(c.trajectory), 4);
}

TEST(AhaPlanner, LaneCostRowsZeroPricesOnlyTheColumnLanes) {
  // 10x10 torus, paper lanes: row 3 runs W, column 3 runs S. lane_cost 10 with lane_cost_rows 0: a move along a
  // row against its lane is free (4 cells E from [2, 3] to [6, 3]), a move along a column against its lane still
  // costs 10 s (from [3, 2] to [3, 6] the 6 cells S round the torus instead of 4 N).
  const Grid g(10, true);
  Hub hub(g, 1);
  const FhaLanes lanes(g, LaneRule::Parity);
  auto against = [&](const Trajectory& tr) { return moves_against(g, lanes, tr); };
  AhaParams p;
  p.lane_cost = 10.0;
  p.lane_cost_rows = 0.0;
  AhaPlanner cols(p, LaneRule::Parity);
  const PlanResult row = cols.plan(request(0, {{2, 3}, Orient::H}, {6, 3}), hub);
  ASSERT_TRUE(row.found);
  EXPECT_EQ(against(row.trajectory), 4);
  EXPECT_EQ(row.trajectory.steps.front().d, Decision::E);
  const PlanResult col = cols.plan(request(0, {{3, 2}, Orient::V}, {3, 6}), hub);
  ASSERT_TRUE(col.found);
  EXPECT_EQ(against(col.trajectory), 0);
  EXPECT_EQ(col.trajectory.steps.front().d, Decision::S);
  // The default (-1) prices rows like columns: the row trip goes W round the torus.
  p.lane_cost_rows = -1.0;
  AhaPlanner both(p, LaneRule::Parity);
  const PlanResult r2 = both.plan(request(0, {{2, 3}, Orient::H}, {6, 3}), hub);
  ASSERT_TRUE(r2.found);
  EXPECT_EQ(against(r2.trajectory), 0);
  // Rows only (lane_cost 0, lane_cost_rows 10): the column trip takes the 4 cells N, the row trip goes W.
  p.lane_cost = 0.0;
  p.lane_cost_rows = 10.0;
  AhaPlanner rows(p, LaneRule::Parity);
  EXPECT_EQ(rows.plan(request(0, {{3, 2}, Orient::V}, {3, 6}), hub).trajectory.steps.front().d, Decision::N);
  EXPECT_EQ(rows.plan(request(0, {{2, 3}, Orient::H}, {6, 3}), hub).trajectory.steps.front().d, Decision::W);
}

TEST(AhaPlanner, WaitsForACrossingVehicle) {
  const Grid g(24, true);
  Hub hub(g, 2);
  // Vehicle 1 crosses row 8 at column 8 northwards, reaching (8, 8) at 4.5 s: vehicle 0 would be there at 4.5 s.
  hub.publish(1, straight(g, {{8, 4}, Orient::V}, Decision::N, 8, 0.0));
  AhaParams p;
  p.delta_s = 4.0;
  AhaPlanner aha(p);
  const PlanResult r = aha.plan(request(0, {{4, 8}, Orient::H}, {12, 8}), hub);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(has(r.trajectory, Decision::Wait) && r.trajectory.steps.size() > 2);
  EXPECT_FALSE(leaves_row(r.trajectory, 8));  // no detour for a side conflict: waiting is cheaper
  // The encounter is really priced: the same query on the plain straight path costs delta_s.
  EXPECT_GT(aha_encounter_cost(hub, p, 0, g.index({8, 8}), Decision::E, Decision::E, 4.5, 5.5), 0.0);
}

TEST(AhaPlanner, CrossingsCostDeltaSAndBlocksDeltaBlock) {
  const Grid g(24, true);
  Hub hub(g, 3);
  hub.publish(1, straight(g, {{8, 4}, Orient::V}, Decision::N, 8, 0.0));  // crosses (8, 8) at about 4.5 s
  hub.publish(2, straight(g, {{10, 8}, Orient::H}, Decision::E, 0, 0.0));  // parked in (10, 8)
  AhaParams p;
  p.delta_h = 11.0;
  p.delta_s = 3.0;
  p.delta_block = 7.0;
  p.delta_0 = 0.5;
  // Driving east through the crossing: a perpendicular encounter, delta_s.
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, g.index({8, 8}), Decision::E, Decision::E, 4.5, 5.5), 3.0);
  // Waiting where the other crosses: a block, delta_block.
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, g.index({8, 8}), Decision::Wait, Decision::E, 4.5, 5.5), 7.0);
  // Driving through the cell of a parked vehicle: a block, delta_block.
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, g.index({10, 8}), Decision::E, Decision::E, 0.5, 1.5), 7.0);
  // Turning there after arriving eastwards: a block (the incoming crossing does not override it).
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, g.index({8, 8}), Decision::Rot, Decision::E, 4.5, 5.5), 7.0);
}

TEST(AhaPlanner, AFinalRestLastsUntilNowOnlyForVehiclesStillHeardFrom) {
  const Grid g(24, true);
  Hub hub(g, 3);
  hub.publish(2, straight(g, {{10, 8}, Orient::H}, Decision::E, 0, 0.0));  // parked in (10, 8) since t = 0
  AhaParams p;
  p.delta_block = 7.0;
  hub.set_now(20.0);
  const int cell = g.index({10, 8});
  // Heard from: its rest is taken to last from now for final_hold (2 s).
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, cell, Decision::E, Decision::E, 20.5, 21.5), 7.0);
  // Silent since t = 1 s (a failed vehicle under faults.visibility: silent): the rest is priced as published,
  // [1, 1 + final_hold] s, and is over long before now.
  hub.set_silent_since(2, 1.0);
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, cell, Decision::E, Decision::E, 20.5, 21.5), 0.0);
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, cell, Decision::E, Decision::E, 2.0, 2.5), 7.0);
  // Silent since 19.5 s, i.e. resting when it was last heard from: priced from then.
  hub.set_silent_since(2, 19.5);
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, cell, Decision::E, Decision::E, 20.5, 21.5), 7.0);
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, cell, Decision::E, Decision::E, 22.5, 23.0), 0.0);
}

TEST(AhaPlanner, FollowingIsFreeWithDeltaZero) {
  const Grid g(24, true);
  Hub hub(g, 2);
  hub.publish(1, straight(g, {{5, 8}, Orient::H}, Decision::E, 10, 0.0));  // just ahead, same direction
  AhaParams p;
  AhaPlanner aha(p);
  const PlanResult r = aha.plan(request(0, {{4, 8}, Orient::H}, {12, 8}), hub);
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(leaves_row(r.trajectory, 8));
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, g.index({7, 8}), Decision::E, Decision::E, 3.5, 4.5), 0.0);
}

TEST(AhaPlanner, IgnoresItsOwnTrajectoryAndStaysBeyondTheHorizon) {
  const Grid g(24, true);
  Hub hub(g, 2);
  hub.publish(0, straight(g, {{12, 8}, Orient::H}, Decision::W, 8, 0.0));
  AhaParams p;
  EXPECT_EQ(aha_encounter_cost(hub, p, 0, g.index({8, 8}), Decision::E, Decision::E, 4.0, 5.0), 0.0);
  EXPECT_GT(aha_encounter_cost(hub, p, 1, g.index({8, 8}), Decision::E, Decision::E, 4.0, 5.0), 0.0);
  EXPECT_EQ(aha_encounter_cost(hub, p, 1, g.index({8, 8}), Decision::E, Decision::E, 40.0, 41.0), 0.0);
}

// The planner prices stays from a per-plan cache of each cell's relevant stays; its plans must be exactly those of
// the direct pricing (same decisions, waits and cost, bit for bit) on a crowded torus with trajectories published
// over the past and future few seconds, final rests and odd parameters (sums that depend on their order).
TEST(AhaPlanner, CachedStaysPlanExactlyLikeTheDirectPricing) {
  const Grid g(16, true);
  const int n = 64;
  Hub hub(g, n);
  Rng rng(11);
  const Limits lim;
  SearchEngine plain;
  SearchResult sr;
  struct Free {
    bool admit(int, int, Decision) const { return true; }
    double penalty(const StepQuery&) const { return 0.0; }
  };
  for (int v = 1; v < n; ++v) {
    const DiscreteState s{g.cell(static_cast<int>(rng.below(g.cells()))), rng.below(2) ? Orient::V : Orient::H};
    SearchSpec spec;
    spec.start = s;
    spec.goal = g.cell(static_cast<int>(rng.below(g.cells())));
    plain.search(g, lim, spec, Free{}, sr);
    hub.publish(v, make_trajectory(g, s, 8.0 * rng.uniform() - 4.0, sr.decisions, sr.waits, lim));
    if (v % 4 == 0) hub.set_silent_since(v, 3.0 * rng.uniform());  // some fell silent (failed): rests as published
  }
  AhaParams p;
  p.delta_h = 7.3;
  p.delta_s = 3.7;
  p.delta_block = 5.1;
  p.delta_0 = 0.3;
  p.time_tol = 0.7;
  p.horizon = 12.0;
  AhaPlanner aha(p);
  SearchEngine direct;
  int differing_costs = 0;  // the encounter costs must matter, or the comparison proves nothing
  for (int k = 0; k < 150; ++k) {
    PlanRequest r = request(0, {g.cell(static_cast<int>(rng.below(g.cells()))), rng.below(2) ? Orient::V : Orient::H},
                            g.cell(static_cast<int>(rng.below(g.cells()))));
    // Half the plans come late, when many trajectories have ended: live vehicles rest from now, silent ones not.
    r.now = k % 2 == 0 ? 3.0 * rng.uniform() : 8.0 + 12.0 * rng.uniform();
    r.cost_scale = k % 5 == 0 ? 0.5 : 1.0;
    hub.set_now(r.now);
    const PlanResult got = aha.plan(r, hub);
    SearchSpec spec;
    spec.start = r.start;
    spec.goal = r.goal;
    spec.timed = true;
    spec.wait_step = p.wait_step;
    spec.horizon = p.horizon;
    spec.max_expansions = p.max_expansions;
    direct.search(g, r.limits, spec, DirectEncounters{hub, p, r.vehicle, r.now, r.cost_scale}, sr);
    ASSERT_EQ(got.found, sr.found) << k;
    const PlanResult want = to_plan_result(g, r, sr);
    ASSERT_EQ(got.trajectory.steps.size(), want.trajectory.steps.size()) << k;
    for (std::size_t i = 0; i < want.trajectory.steps.size(); ++i) {
      EXPECT_EQ(got.trajectory.steps[i].s, want.trajectory.steps[i].s) << k << " step " << i;
      EXPECT_EQ(got.trajectory.steps[i].d, want.trajectory.steps[i].d) << k << " step " << i;
      EXPECT_EQ(got.trajectory.steps[i].t, want.trajectory.steps[i].t) << k << " step " << i;
    }
    EXPECT_EQ(got.expanded, sr.expanded) << k;
    SearchSpec free_spec = spec;
    SearchResult fr;
    plain.search(g, r.limits, free_spec, Free{}, fr);
    differing_costs += fr.cost != sr.cost;
  }
  EXPECT_GT(differing_costs, 30);
}

}  // namespace hw
