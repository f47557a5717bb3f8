// The Box2D backend: timing and accuracy against the exact profile, sleeping, force saturation, the torus seam,
// parameter errors. Contact counting is in box2d_contacts_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/box2d_dynamics.hpp"
#include "physics/dynamics_factory.hpp"
#include "physics/ideal_dynamics.hpp"
#include "src/core/input_error.hpp"
#include "tests/physics/box2d_test_util.hpp"

namespace hw {
namespace {

TEST(Box2dDynamics, OneCellRestToRestArrivesInTwoSecondsLikeTheIdealProfile) {
  const DynamicsDef def = def_of(20);
  Box2dDynamics dyn(def, ParamSet{});
  std::vector<VehicleState> s(1, VehicleState{5.5, 5.5, 0.0, 0.0, 0.0});
  dyn.reset(s);
  const std::vector<MotionGoal> g(1, translate_x(6.5, 5.5));
  int steps = 0;
  for (; steps < 1000; ++steps) {
    if (std::abs(s[0].x - 6.5) <= dyn.arrive_tol() && std::abs(s[0].v) <= dyn.rest_tol()) break;
    dyn.step(g, def.dt, s);
  }
  EXPECT_EQ(steps, 200);  // 2.0 s at dt = 0.01, as rest_to_rest_time(1) says
  EXPECT_NEAR(s[0].x, 6.5, 1e-4);
  EXPECT_NEAR(s[0].y, 5.5, 1e-5);
  EXPECT_NEAR(s[0].theta, 0.0, 1e-6);
  EXPECT_LE(dyn.peak_force_ratio(), 1.0 + 1e-3);  // the feed-forward alone: |F| <= m u_max on the nominal path
}

TEST(Box2dDynamics, FollowsTheIdealBackendStepByStepOnACruise) {
  const DynamicsDef def = def_of(30);
  Box2dDynamics box(def, ParamSet{});
  std::vector<VehicleState> sb(1, VehicleState{2.5, 7.5, 0.0, 0.0, 0.0});
  std::vector<VehicleState> si = sb;
  box.reset(sb);
  const std::vector<MotionGoal> g(1, translate_x(22.5, 7.5));
  double worst = 0.0, worst_v = 0.0;
  for (int k = 0; k < 2300; ++k) {
    box.step(g, def.dt, sb);
    ideal_advance(def.grid, def.limits, g[0], def.dt, si[0]);
    worst = std::max(worst, std::abs(sb[0].x - si[0].x));
    worst_v = std::max(worst_v, std::abs(sb[0].v - si[0].v));
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst_v, 0.011);  // the end-of-step speed estimate is exact except one step after a kink
  EXPECT_EQ(si[0].x, 22.5);
  EXPECT_NEAR(sb[0].x, 22.5, 1e-4);
}

TEST(Box2dDynamics, HoldsStillForTenSeconds) {
  const DynamicsDef def = def_of(50);
  Box2dDynamics dyn(def, ParamSet{});
  std::vector<VehicleState> s(1, VehicleState{47.5, 33.5, std::numbers::pi / 2, 0.0, 0.0});
  dyn.reset(s);
  const std::vector<MotionGoal> g(1, MotionGoal{MotionGoal::Kind::Hold, Orient::V, 1, 47.5, 33.5, std::numbers::pi / 2});
  for (int k = 0; k < 1000; ++k) dyn.step(g, def.dt, s);
  EXPECT_NEAR(s[0].x, 47.5, 1e-5);
  EXPECT_NEAR(s[0].y, 33.5, 1e-5);
  EXPECT_NEAR(s[0].theta, std::numbers::pi / 2, 1e-6);
  EXPECT_EQ(s[0].v, 0.0);  // reported exactly 0 at rest (the simulator's stall test compares with 0)
  EXPECT_EQ(s[0].omega, 0.0);
}

TEST(Box2dDynamics, AVehicleRestingOnItsGoalSleepsUnlessSleepIsOffAndWakesForANewGoal) {
  const DynamicsDef def = def_of(20);
  for (const double sleep : {0.0, 1.0}) {
    ParamSet p;
    p.values["sleep"] = {sleep, 0, 0};
    Box2dDynamics dyn(def, p);
    std::vector<VehicleState> s(1, VehicleState{5.5, 5.5, 0.0, 0.0, 0.0});
    dyn.reset(s);
    std::vector<MotionGoal> g(1, hold(s[0]));
    for (int k = 0; k < 500; ++k) dyn.step(g, def.dt, s);
    EXPECT_EQ(dyn.awake_body_steps(), sleep == 0.0 ? 500 : 1) << "sleep " << sleep;
    EXPECT_NEAR(s[0].x, 5.5, 1e-5);
    g[0] = translate_x(6.5, 5.5);  // the new goal wakes it: one cell in 2 s as ever
    int steps = 0;
    for (; steps < 1000 && !(std::abs(s[0].x - 6.5) <= dyn.arrive_tol() && s[0].v == 0.0); ++steps) dyn.step(g, def.dt, s);
    EXPECT_EQ(steps, 200) << "sleep " << sleep;
  }
}

TEST(Box2dDynamics, AnAbruptHoldIsObeyedOnlyAsFastAsTheSaturatedForceAllows) {
  // The ideal backend stops instantly on a Hold; a rigid body driven by forces cannot: it brakes at the
  // saturation limit m*u_max*(1 + margin), so stopping from v_max takes at least 1/(1.25) s.
  const DynamicsDef def = def_of(40);
  Box2dDynamics dyn(def, ParamSet{});
  std::vector<VehicleState> s(1, VehicleState{5.5, 5.5, 0.0, 0.0, 0.0});
  dyn.reset(s);
  std::vector<MotionGoal> g(1, translate_x(25.5, 5.5));
  for (int k = 0; k < 300; ++k) dyn.step(g, def.dt, s);
  ASSERT_NEAR(s[0].v, 1.0, 1e-3);
  g[0] = hold(s[0]);
  const double margin = TrackingGains{}.margin;
  // Acceleration from the positions (second differences), which the reported speed estimate cannot blur.
  double x0 = s[0].x, x1 = s[0].x - s[0].v * def.dt;  // x1: a step earlier at the cruise speed
  int steps_to_stop = 0;
  for (int k = 0; k < 500 && s[0].v > 0.0; ++k, ++steps_to_stop) {
    dyn.step(g, def.dt, s);
    const double accel = (s[0].x - 2.0 * x0 + x1) / (def.dt * def.dt);
    EXPECT_GE(accel, -def.limits.u_max * (1.0 + margin) - 0.05) << "step " << k;
    x1 = x0;
    x0 = s[0].x;
  }
  EXPECT_GE(steps_to_stop * def.dt, 1.0 / (1.0 + margin) - 0.02);
  EXPECT_NEAR(dyn.peak_force_ratio(), 1.0 + margin, 1e-9);
}

TEST(Box2dDynamics, CrossesTheTorusSeamKeepingSpeedAndStayingInRange) {
  const DynamicsDef def = def_of(10);
  Box2dDynamics dyn(def, ParamSet{});
  std::vector<VehicleState> s(1, VehicleState{7.5, 2.5, 0.0, 0.0, 0.0});
  dyn.reset(s);
  const std::vector<MotionGoal> g(1, translate_x(2.5, 2.5));  // 5 cells east, across x = 10
  bool wrapped = false;
  for (int k = 0; k < 700; ++k) {
    const VehicleState before = s[0];
    dyn.step(g, def.dt, s);
    ASSERT_GE(s[0].x, 0.0);
    ASSERT_LT(s[0].x, 10.0);
    EXPECT_LE(std::abs(def.grid.delta(before.x, s[0].x)), def.limits.v_max * def.dt + 1e-4);
    // Speed continuous through the teleport (a step changes it by u dt, plus half a step of a change of command).
    EXPECT_LE(std::abs(s[0].v - before.v), 1.5 * def.limits.u_max * def.dt + 1e-3);
    wrapped = wrapped || s[0].x < before.x;
  }
  EXPECT_TRUE(wrapped);
  EXPECT_NEAR(s[0].x, 2.5, 1e-4);
  EXPECT_EQ(s[0].v, 0.0);
}

TEST(Box2dDynamics, RejectsUnknownParametersAndStepsBox2dWouldClamp) {
  DynamicsDef def = def_of(20);
  ParamSet p;
  p.file = "s.yaml";
  p.values["pos_gian"] = {1.0, 4, 3};
  EXPECT_THROW(make_dynamics("box2d", def, p), InputError);
  p.values.clear();
  p.values["force_margin"] = {-1.0, 5, 3};
  EXPECT_THROW(make_dynamics("box2d", def, p), InputError);
  p.values.clear();
  p.values["vel_gain"] = {250.0, 6, 3};  // kd*dt = 2.5: the discrete loop diverges
  EXPECT_THROW(make_dynamics("box2d", def, p), InputError);
  def.dt = 0.05;  // the default gains scale with dt and stay stable
  EXPECT_NO_THROW(make_dynamics("box2d", def, ParamSet{}));
  def.dt = 0.01;
  def.limits.v_max = 200.0;  // 2 cells per step at dt = 0.01
  EXPECT_THROW(make_dynamics("box2d", def, ParamSet{}), InputError);
  EXPECT_NE(box2d_def_problem(def), "");
}

}  // namespace
}  // namespace hw

namespace hw {
namespace {

// Fault modes (faults.rogue) reach the bodies through the reference profile: the body follows it with forces.
TEST(Box2dDynamics, WeakBrakesAndAStuckThrottleDriveTheBodyLikeTheIdealProfile) {
  for (const bool throttle : {false, true}) {
    SCOPED_TRACE(throttle ? "stuck throttle" : "weak brakes");
    const DynamicsDef def = def_of(40);
    Box2dDynamics box(def, ParamSet{});
    std::vector<VehicleState> b(1, VehicleState{5.5, 5.5, 0.0, 0.0, 0.0});
    std::vector<VehicleState> ideal = b;
    box.reset(b);
    MotionGoal g = throttle ? MotionGoal{MotionGoal::Kind::Throttle, Orient::H, 1, 5.5, 5.5, 0.0} : translate_x(7.5, 5.5);
    g.brake_fraction = throttle ? 1.0 : 0.25;
    const std::vector<MotionGoal> goals(1, g);
    for (int k = 0; k < 300; ++k) {
      box.step(goals, def.dt, b);
      ideal_advance(def.grid, def.limits, g, def.dt, ideal[0]);
    }
    EXPECT_NEAR(b[0].x, ideal[0].x, 1e-3);
    EXPECT_NEAR(b[0].v, ideal[0].v, 1e-3);
    // Either way the body is well past the point a nominal vehicle would be at rest on (7.5).
    EXPECT_GT(b[0].x, 7.5 + 0.3);
  }
}

}  // namespace
}  // namespace hw
