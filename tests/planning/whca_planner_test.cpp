// WHCA*: paths planned in hub order never overlap in space-time within the window; beyond it they may.
#include "planning/whca_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/search_engine.hpp"
#include "src/core/hub.hpp"
#include "src/core/map_generator.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

struct Stay {
  int cell;
  double t0, t1;  // centre reached, next centre reached (final rest: + hold), s
  int next;       // next cell (-1 at the end)
};

std::vector<Stay> stays(const Grid& g, const Trajectory& tr, double hold) {
  std::vector<Stay> out;
  for (std::size_t k = 0; k < tr.steps.size(); ++k) {
    const bool last = k + 1 == tr.steps.size();
    out.push_back({g.index(tr.steps[k].s.cell), tr.steps[k].t, last ? tr.steps[k].t + hold : tr.steps[k + 1].t,
                   last ? -1 : g.index(tr.steps[k + 1].s.cell)});
  }
  return out;
}

/// Number of space-time conflicts between two trajectories that begin before `until` (same cell at overlapping
/// times, or a swap of two cells at overlapping times).
int conflicts(const Grid& g, const Trajectory& a, const Trajectory& b, double hold, double until) {
  int n = 0;
  const auto sa = stays(g, a, hold), sb = stays(g, b, hold);
  for (const Stay& x : sa) {
    for (const Stay& y : sb) {
      const double lo = std::max(x.t0, y.t0), hi = std::min(x.t1, y.t1);
      if (lo >= until - 1e-9) continue;
      if (x.cell == y.cell && hi - lo > 1e-6) ++n;
      if (x.next >= 0 && x.next == y.cell && y.next == x.cell && hi - lo > 1e-6) ++n;
    }
  }
  return n;
}

Trajectory stay_at(Cell c, Orient r, double t) {
  Trajectory tr;
  tr.steps.push_back({{c, r}, t, Decision::Wait, 0.0});
  return tr;
}

}  // namespace

TEST(WhcaPlanner, HeadOnMeetingIsAvoidedWithinTheWindow) {
  const Grid g(14, 3, false, {});
  Hub hub(g, 2);
  WhcaParams p;
  p.window = 10.0;
  WhcaPlanner planner(p);
  PlanRequest a;
  a.vehicle = 0;
  a.start = {{0, 1}, Orient::H};
  a.goal = {9, 1};
  hub.publish(1, stay_at({13, 1}, Orient::H, 0.0));
  PlanResult ra = planner.plan(a, hub);
  ASSERT_TRUE(ra.found);
  hub.publish(0, ra.trajectory);
  PlanRequest b = a;
  b.vehicle = 1;
  b.start = {{13, 1}, Orient::H};
  b.goal = {2, 1};  // straight along vehicle 0's row, head-on
  PlanResult rb = planner.plan(b, hub);
  ASSERT_TRUE(rb.found);
  EXPECT_EQ(conflicts(g, ra.trajectory, rb.trajectory, p.final_hold, p.window), 0);
  EXPECT_EQ(planner.fallbacks() + planner.boxed(), 0);
  // The constraint mattered: the plain shortest path for b meets a.
  SearchEngine engine;
  SearchResult sr;
  struct Free {
    bool admit(int, int, Decision) const { return true; }
    double penalty(const StepQuery&) const { return 0.0; }
  };
  SearchSpec spec;
  spec.start = b.start;
  spec.goal = b.goal;
  engine.search(g, b.limits, spec, Free{}, sr);
  ASSERT_TRUE(sr.found);
  const Trajectory plain = make_trajectory(g, b.start, 0.0, sr.decisions, sr.waits, b.limits);
  EXPECT_GT(conflicts(g, ra.trajectory, plain, p.final_hold, p.window), 0);
  EXPECT_GT(rb.trajectory.arrival(), plain.arrival());
}

TEST(WhcaPlanner, FleetPathsNeverOverlapWithinTheWindow) {
  const MapData m = generate_warehouse(WarehouseParams{});
  const Grid g(m.width, m.height, false, m.blocked);
  for (const bool unit_time : {false, true}) {
    SCOPED_TRACE(unit_time ? "unit time" : "full dynamics");
    constexpr int kN = 60;
    Hub hub(g, kN);
    WhcaParams p;
    WhcaPlanner planner(p);
    Limits lim;
    if (unit_time) {
      lim.unit_time = true;
      lim.u_max = lim.alpha_max = std::numeric_limits<double>::infinity();
    }
    Rng rng(7);
    std::vector<int> free;
    for (int c = 0; c < g.cells(); ++c)
      if (!g.blocked(g.cell(c))) free.push_back(c);
    std::vector<DiscreteState> start(kN);
    for (int v = 0; v < kN; ++v) {
      std::swap(free[v], free[v + rng.below(free.size() - v)]);
      start[v] = {g.cell(free[v]), rng.below(2) ? Orient::V : Orient::H};
      hub.publish(v, stay_at(start[v].cell, start[v].r, 0.0));
    }
    std::vector<Trajectory> plans(kN);
    std::vector<bool> fell(kN, false);
    for (int v = 0; v < kN; ++v) {
      PlanRequest req;
      req.vehicle = v;
      req.start = start[v];
      req.goal = g.cell(m.endpoints[rng.below(m.endpoints.size())]);
      req.limits = lim;
      PlanResult r = planner.plan(req, hub);
      ASSERT_TRUE(r.found);
      hub.publish(v, r.trajectory);
      plans[v] = r.trajectory;
      fell[v] = planner.fell_back();
    }
    // A vehicle boxed in by paths planned before it (they saw only its start cell, for final_hold) falls back to
    // the plain path; those are rare and excluded, every other pair must be conflict-free within the window.
    EXPECT_LE(planner.fallbacks() + planner.boxed(), kN / 20);
    int total = 0, beyond = 0;
    for (int a = 0; a < kN; ++a)
      for (int b = a + 1; b < kN; ++b) {
        if (fell[a] || fell[b]) continue;
        total += conflicts(g, plans[a], plans[b], p.final_hold, p.window);
        beyond += conflicts(g, plans[a], plans[b], p.final_hold, 1e9);
      }
    EXPECT_EQ(total, 0);
    RecordProperty(unit_time ? "conflicts_beyond_window_unit" : "conflicts_beyond_window", beyond);
  }
}

TEST(WhcaPlanner, CutAtFirstBreakPointAfterPeriod) {
  const Grid g(20, 20, false, {});
  Limits lim;
  // E x3 (leg ends at t = 4), Rot (1 s), N x3.
  const std::vector<Decision> d = {Decision::E, Decision::E, Decision::E, Decision::Rot,
                                   Decision::N, Decision::N, Decision::N};
  const Trajectory tr = make_trajectory(g, {{1, 1}, Orient::H}, 0.0, d, {}, lim);
  EXPECT_EQ(whca_cut(tr, 0.0, 2.0), 3u);  // stop where the turn begins (at rest there anyway)
  EXPECT_EQ(whca_cut(tr, 0.0, 4.5), 4u);        // at rest after the turn, before the leg north
  EXPECT_EQ(whca_cut(tr, 0.0, 5.5), d.size());  // no break point after 5.5 s but the end
  EXPECT_EQ(whca_cut(tr, 0.0, 0.0), 3u);
}

}  // namespace hw

namespace hw {

TEST(WhcaPlanner, AFinalRestBlocksUntilNowOnlyForVehiclesStillHeardFrom) {
  const Grid g(24, true);
  Hub hub(g, 3);
  const Limits lim;
  hub.publish(2, make_trajectory(g, {{10, 8}, Orient::H}, 0.0, {}, {}, lim));  // parked in (10, 8) since t = 0
  const WhcaParams p;
  StepQuery q;
  q.from = q.to = g.index({10, 8});
  q.d = Decision::Wait;
  q.t0 = 1.5;  // beyond reserved_hold: only the published trajectory counts
  q.t1 = 2.0;
  EXPECT_TRUE(whca_conflict(hub, p, lim, 0, 20.0, q)) << "a vehicle still heard from rests from now on";
  hub.set_silent_since(2, 1.0);  // silent failure at 1 s: its rest is taken as published, [0, 1 + final_hold]
  EXPECT_FALSE(whca_conflict(hub, p, lim, 0, 20.0, q));
}

}  // namespace hw
