// Stall priority, planner side: the yield test, and AHA and WHCA* plans with `yield_to` and `priority`.
#include "planning/yield_constraint.hpp"

#include <gtest/gtest.h>

#include "planning/aha_planner.hpp"
#include "planning/whca_planner.hpp"
#include "src/core/hub.hpp"

namespace hw {
namespace {

// Vehicle 1 drives west along row 1 of a bounded 12 x 3 floor from [11,1] to [0,1], starting at t = 0.
Trajectory westward(const Grid& g, const Limits& lim) {
  return make_trajectory(g, {{11, 1}, Orient::H}, 0.0, std::vector<Decision>(11, Decision::W), {}, lim);
}

// True if trajectory a stays in a cell while b does (both stays widened by `margin`, final rests held 2 s).
bool meet(const Trajectory& a, const Trajectory& b, double margin) {
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    const double a0 = a.steps[i].t, a1 = i + 1 < a.steps.size() ? a.steps[i + 1].t : a0 + 2.0;
    for (std::size_t k = 0; k < b.steps.size(); ++k) {
      if (!(a.steps[i].s.cell == b.steps[k].s.cell)) continue;
      const double b0 = b.steps[k].t, b1 = k + 1 < b.steps.size() ? b.steps[k + 1].t : b0 + 2.0;
      if (a0 - margin < b1 && b0 - margin < a1) return true;
    }
  }
  return false;
}

}  // namespace

TEST(YieldConstraint, OnlyTheListedVehiclesInsideTheWindowCount) {
  const Grid g(12, 3, false, {});
  Limits lim;
  Hub hub(g, 3);
  const Trajectory tr = westward(g, lim);
  hub.publish(1, tr);
  // Vehicle 1 is in [5,1] around tr.steps[6].t. A step of vehicle 0 into [5,1] then meets it.
  const double t5 = tr.steps[6].t;
  StepQuery q;
  q.from = g.index({5, 0});
  q.to = g.index({5, 1});
  q.d = Decision::N;
  q.t0 = t5;
  q.t1 = t5 + 1.0;
  const YieldTest test{20.0, 0.5, 2.0};
  const int one[] = {1}, two[] = {2};
  EXPECT_TRUE(yield_conflict(hub, one, lim, test, 0, 0.0, q));
  EXPECT_FALSE(yield_conflict(hub, {}, lim, test, 0, 0.0, q));   // nobody to yield to
  EXPECT_FALSE(yield_conflict(hub, two, lim, test, 0, 0.0, q));  // vehicle 2 published nothing
  EXPECT_FALSE(yield_conflict(hub, one, lim, test, 1, 0.0, q));  // its own stays
  // Long after vehicle 1 has passed, or beyond the window: no conflict.
  StepQuery late = q;
  late.t0 = t5 + 10.0;
  late.t1 = t5 + 11.0;
  EXPECT_FALSE(yield_conflict(hub, one, lim, test, 0, 0.0, late));
  EXPECT_FALSE(yield_conflict(hub, one, lim, YieldTest{t5 - 1.0, 0.5, 2.0}, 0, 0.0, q));
}

TEST(YieldConstraint, AhaAndWhcaKeepClearOfTheVehicleTheyYieldToAndAPriorityPlanIgnoresTheOthers) {
  const Grid g(12, 3, false, {});
  Hub hub(g, 2);
  PlanRequest req;
  req.vehicle = 0;
  req.start = {{0, 1}, Orient::H};
  req.goal = {11, 1};
  const Trajectory theirs = westward(g, req.limits);
  hub.publish(1, theirs);
  const int one[] = {1};
  AhaPlanner aha{AhaParams{}};
  WhcaPlanner whca{WhcaParams{}};
  for (Planner* p : {static_cast<Planner*>(&aha), static_cast<Planner*>(&whca)}) {
    SCOPED_TRACE(std::string(p->name()));
    // Yielding: no stay of vehicle 0 overlaps one of vehicle 1 (it leaves the row, or waits for it to pass).
    req.yield_to = one;
    req.priority = false;
    const PlanResult y = p->plan(req, hub);
    ASSERT_TRUE(y.found);
    EXPECT_FALSE(meet(y.trajectory, theirs, 0.5));
    // With priority: straight along the row as if vehicle 1 were not there (it yields), arriving earliest.
    req.yield_to = {};
    req.priority = true;
    const PlanResult pr = p->plan(req, hub);
    ASSERT_TRUE(pr.found);
    EXPECT_TRUE(meet(pr.trajectory, theirs, 0.5));  // they would swap cells
    for (const TrajStep& s : pr.trajectory.steps) EXPECT_EQ(s.s.cell.j, 1);
    EXPECT_LT(pr.trajectory.steps.back().t, y.trajectory.steps.back().t);
  }
}

}  // namespace hw
