// The Box2D backend: timing and accuracy against the exact profile, force saturation, the torus seam,
// contact counting in the plane, across the seam and with obstacles, parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/box2d_dynamics.hpp"
#include "physics/dynamics_factory.hpp"
#include "physics/ideal_dynamics.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

DynamicsDef def_of(int size, std::vector<std::uint8_t> blocked = {}) {
  DynamicsDef d;
  d.grid = Grid(size, true, std::move(blocked));
  return d;
}

MotionGoal translate_x(double x, double y, int sign = 1) {
  return {MotionGoal::Kind::Translate, Orient::H, sign, x, y, 0.0};
}

MotionGoal hold(const VehicleState& s) { return {MotionGoal::Kind::Hold, Orient::H, 1, s.x, s.y, 0.0}; }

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

long contacts_after_hold(const DynamicsDef& def, std::vector<VehicleState> s, int steps = 3, long* obstacles = nullptr) {
  Box2dDynamics dyn(def, ParamSet{});
  dyn.reset(s);
  std::vector<MotionGoal> g;
  for (const VehicleState& v : s) g.push_back({MotionGoal::Kind::Hold, orient_of(v.theta), 1, v.x, v.y, v.theta});
  for (int k = 0; k < steps; ++k) dyn.step(g, def.dt, s);
  if (obstacles) *obstacles = dyn.obstacle_contacts();
  return dyn.vehicle_contacts();
}

TEST(Box2dContacts, CountsOverlapsInThePlaneAndAcrossTheSeamButNotNeighbours) {
  const DynamicsDef def = def_of(20);
  // Footprint 0.7 x 0.5: centres 0.6 apart along x overlap, 1.0 apart (neighbouring cells) do not.
  EXPECT_EQ(contacts_after_hold(def, {{5.5, 5.5, 0, 0, 0}, {6.1, 5.5, 0, 0, 0}}), 1);
  EXPECT_EQ(contacts_after_hold(def, {{5.5, 5.5, 0, 0, 0}, {6.5, 5.5, 0, 0, 0}}), 0);
  EXPECT_EQ(contacts_after_hold(def, {{0.2, 5.5, 0, 0, 0}, {19.8, 5.5, 0, 0, 0}}), 1);    // across x = L
  EXPECT_EQ(contacts_after_hold(def, {{0.5, 5.5, 0, 0, 0}, {19.5, 5.5, 0, 0, 0}}), 0);    // neighbours across
  EXPECT_EQ(contacts_after_hold(def, {{7.5, 0.2, 0, 0, 0}, {7.5, 19.9, 0, 0, 0}}), 1);    // across y = L
  EXPECT_EQ(contacts_after_hold(def, {{0.1, 0.1, 0, 0, 0}, {19.85, 19.9, 0, 0, 0}}), 1);  // across the corner
  // Touching through the skin: edges 0.005 apart do not touch, overlapping by 0.005 do.
  EXPECT_EQ(contacts_after_hold(def, {{0.2, 5.5, 0, 0, 0}, {19.495, 5.5, 0, 0, 0}}), 0);
  EXPECT_EQ(contacts_after_hold(def, {{0.2, 5.5, 0, 0, 0}, {19.505, 5.5, 0, 0, 0}}), 1);
}

TEST(Box2dContacts, APairStayingInContactIsCountedOnceWhileCrossingTheSeam) {
  const DynamicsDef def = def_of(10);
  Box2dDynamics dyn(def, ParamSet{});
  // Two vehicles overlapping by 0.05, driven east in lock step across x = 10.
  std::vector<VehicleState> s = {{8.85, 4.5, 0, 0, 0}, {9.5, 4.5, 0, 0, 0}};
  dyn.reset(s);
  const std::vector<MotionGoal> g = {translate_x(1.85, 4.5), translate_x(2.5, 4.5)};
  for (int k = 0; k < 600; ++k) dyn.step(g, def.dt, s);
  EXPECT_EQ(dyn.vehicle_contacts(), 1);
  EXPECT_LT(s[0].x, 3.0);  // both crossed
  EXPECT_LT(s[1].x, 3.0);
}

TEST(Box2dContacts, RigidBodiesPushedTogetherDoNotPassThroughEachOther) {
  const DynamicsDef def = def_of(20);
  Box2dDynamics dyn(def, ParamSet{});
  std::vector<VehicleState> s = {{5.5, 5.5, 0, 0, 0}, {8.5, 5.5, 0, 0, 0}};
  dyn.reset(s);
  // Each is told to drive to the other's start: a head-on collision.
  const std::vector<MotionGoal> g = {translate_x(8.5, 5.5, 1), translate_x(5.5, 5.5, -1)};
  double min_gap = 1e9;
  for (int k = 0; k < 500; ++k) {
    dyn.step(g, def.dt, s);
    min_gap = std::min(min_gap, s[1].x - s[0].x);
  }
  EXPECT_GE(dyn.vehicle_contacts(), 1);
  EXPECT_GT(min_gap, 0.7 - 0.05);  // centres never closer than one length minus solver slop
}

// Drives vehicle 1 east into vehicle 0, which holds its cell (and sleeps there: nothing moves it), and returns
// the first step whose count is 1 and the first step whose start poses overlap (centre gap along x, wrap-aware,
// at most the footprint length): Box2D's narrow phase and the seam scan both see the poses at the step's start.
struct FirstTouch {
  int counted = -1;
  int overlapping = -1;
  long contacts_at_end = 0;
  long awake_before_touch = 0;  // body-steps integrated before the first overlapping step
};

FirstTouch drive_into_held(const DynamicsDef& def, VehicleState held, VehicleState mover, double target_x) {
  Box2dDynamics dyn(def, ParamSet{});
  std::vector<VehicleState> s = {held, mover};
  dyn.reset(s);
  const std::vector<MotionGoal> g = {hold(held), translate_x(target_x, mover.y)};
  FirstTouch r;
  for (int k = 0; k < 600; ++k) {
    const double gap = std::abs(def.grid.delta(s[0].x, s[1].x));
    // No start pose inside the float fuzz of the touching distance (the test's poses are chosen so).
    EXPECT_GT(std::abs(gap - def.footprint.length), 1e-4) << "step " << k;
    if (r.overlapping < 0 && gap <= def.footprint.length) {
      r.overlapping = k;
      r.awake_before_touch = dyn.awake_body_steps();
    }
    dyn.step(g, def.dt, s);
    if (r.counted < 0 && dyn.vehicle_contacts() > 0) r.counted = k;
  }
  r.contacts_at_end = dyn.vehicle_contacts();
  return r;
}

TEST(Box2dContacts, ATouchIsCountedInTheStepItBeginsAlsoWhenTheHitVehicleSleeps) {
  const DynamicsDef def = def_of(20);
  // Vehicle 1 starts 3 cells west of vehicle 0 and is sent to vehicle 0's place: it runs into it.
  const FirstTouch r = drive_into_held(def, {5.5, 5.5, 0, 0, 0}, {2.503, 5.5, 0, 0, 0}, 5.503);
  ASSERT_GT(r.overlapping, 100);  // the held vehicle had time to fall asleep first ...
  EXPECT_LT(r.awake_before_touch, r.overlapping + 10);  // ... and did: only the mover was integrated
  EXPECT_EQ(r.counted, r.overlapping);
  EXPECT_EQ(r.contacts_at_end, 1);  // pressed together from then on: one contact
}

TEST(Box2dContacts, ATouchAcrossTheSeamIsCountedInTheStepItBegins) {
  const DynamicsDef def = def_of(20);
  // Vehicle 0 holds cell (0, 5); vehicle 1 comes from x = 17.5 eastwards across x = 20 into it. The boxes
  // touch while vehicle 1's centre is still below 20: only the seam scan can see it.
  const FirstTouch r = drive_into_held(def, {0.5, 5.5, 0, 0, 0}, {17.503, 5.5, 0, 0, 0}, 0.503);
  ASSERT_GT(r.overlapping, 100);
  EXPECT_EQ(r.counted, r.overlapping);
  EXPECT_GE(r.contacts_at_end, 1);
}

TEST(Box2dContacts, CountsContactsWithObstaclesSeparately) {
  std::vector<std::uint8_t> blocked(20 * 20, 0);
  blocked[5 * 20 + 6] = 1;   // cell (6, 5)
  blocked[8 * 20 + 19] = 1;  // cell (19, 8), next to the seam
  const DynamicsDef def = def_of(20, blocked);
  long obstacles = -1;
  EXPECT_EQ(contacts_after_hold(def, {{5.5, 5.5, 0, 0, 0}}, 3, &obstacles), 0);
  EXPECT_EQ(obstacles, 0);  // a vehicle in the neighbouring cell does not touch the shelf
  EXPECT_EQ(contacts_after_hold(def, {{5.7, 5.5, 0, 0, 0}}, 3, &obstacles), 0);
  EXPECT_EQ(obstacles, 1);
  EXPECT_EQ(contacts_after_hold(def, {{0.2, 8.5, 0, 0, 0}}, 3, &obstacles), 0);
  EXPECT_EQ(obstacles, 1);  // across the seam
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
