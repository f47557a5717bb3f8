// Model mismatch of the Box2D backend: how the mismatch keys resolve per vehicle (number, list, spread), their
// errors, and what each does to a body (heavier, damped, late, noisy, weaker) while nominal keys change nothing.
#include "physics/box2d_mismatch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "physics/box2d_dynamics.hpp"
#include "planning/planner_factory.hpp"
#include "src/core/input_error.hpp"
#include "src/core/scenario.hpp"
#include "src/core/state_hasher.hpp"
#include "tests/physics/box2d_test_util.hpp"

namespace hw {
namespace {

ParamSet physics_of(const std::string& block) {
  return parse_scenario("grid: {size: 8}\nvehicles: {count: 4}\nphysics: " + block + "\n", "<mm>", planner_catalog()).physics;
}

/// The error message of loading the physics block `block` and building the backend ("" if none).
std::string error_of(const std::string& block) {
  try {
    const ParamSet p = physics_of(block);
    Box2dDynamics dyn(def_of(8), p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// x of a body after `steps` physics steps of a translation one cell east from rest at (2.5, 2.5).
std::vector<double> xs_translating(const ParamSet& p, int steps, std::uint64_t seed = 1) {
  DynamicsDef def = def_of(20);
  def.seed = seed;
  Box2dDynamics dyn(def, p);
  std::vector<VehicleState> s(1, VehicleState{2.5, 2.5, 0.0, 0.0, 0.0});
  dyn.reset(s);
  const std::vector<MotionGoal> g(1, translate_x(3.5, 2.5));
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    dyn.step(g, def.dt, s);
    out.push_back(s[0].x);
  }
  return out;
}

ParamSet one(const std::string& key, double v) {
  ParamSet p;
  p.values[key] = {v, 0, 0};
  return p;
}

TEST(Box2dMismatch, NumbersListsAndSpreadsResolvePerVehicle) {
  const auto m = resolve_mismatch(physics_of("{mass_scale: 2, delay_steps: [0, 1, 3], heading_noise: 0.01}"), 4, 7);
  ASSERT_EQ(m.size(), 4u);
  for (const Mismatch& x : m) EXPECT_EQ(x.mass_scale, 2.0);
  EXPECT_EQ(m[0].delay_steps, 0);
  EXPECT_EQ(m[1].delay_steps, 1);
  EXPECT_EQ(m[2].delay_steps, 3);
  EXPECT_EQ(m[3].delay_steps, 0);  // the list repeats
  EXPECT_EQ(m[3].heading_noise, 0.01);
  EXPECT_FALSE(m[0].nominal());
  EXPECT_TRUE(resolve_mismatch(ParamSet{}, 3, 1)[2].nominal());

  const ParamSet sp = physics_of("{mass_scale: {spread: [1, 2]}, delay_steps: {spread: [1, 3]}}");
  const auto a = resolve_mismatch(sp, 200, 1);
  const auto b = resolve_mismatch(sp, 200, 1);
  const auto c = resolve_mismatch(sp, 200, 2);
  double lo = 9, hi = 0;
  int delays[4] = {0, 0, 0, 0};
  bool differs = false;
  for (int i = 0; i < 200; ++i) {
    lo = std::min(lo, a[i].mass_scale);
    hi = std::max(hi, a[i].mass_scale);
    ASSERT_GE(a[i].delay_steps, 1);
    ASSERT_LE(a[i].delay_steps, 3);
    ++delays[a[i].delay_steps];
    EXPECT_EQ(a[i].mass_scale, b[i].mass_scale);  // the same seed draws the same fleet
    differs = differs || a[i].mass_scale != c[i].mass_scale;
  }
  EXPECT_GE(lo, 1.0);
  EXPECT_LT(hi, 2.0);
  EXPECT_LT(lo, 1.1);  // the draws cover the range
  EXPECT_GT(hi, 1.9);
  EXPECT_GT(delays[1], 0);
  EXPECT_GT(delays[3], 0);  // both ends of the integer range are drawn
  EXPECT_TRUE(differs);
}

TEST(Box2dMismatch, BadValuesNameTheirPlace) {
  // Line 3 is the physics block; columns point at the value.
  EXPECT_NE(error_of("{mass_scale: 0}").find("<mm>:3:23: 'mass_scale' = 0 is outside [0.1, 10]"), std::string::npos)
      << error_of("{mass_scale: 0}");
  EXPECT_NE(error_of("{delay_steps: 1.5}").find(":3:24: 'delay_steps' must be a whole number"), std::string::npos)
      << error_of("{delay_steps: 1.5}");
  EXPECT_NE(error_of("{mass_scal: 2}").find(":3:22: unknown key 'mass_scal'"), std::string::npos) << error_of("{mass_scal: 2}");
  EXPECT_NE(error_of("{mass_scale: {spread: [2, 1]}}").find("needs lo <= hi"), std::string::npos);
  EXPECT_NE(error_of("{mass_scale: {spread: [1, 2, 3]}}").find("must be a list [lo, hi]"), std::string::npos);
  EXPECT_NE(error_of("{mass_scale: {spread: 2}}").find("must be a list [lo, hi]"), std::string::npos);
  EXPECT_NE(error_of("{mass_scale: 2, mass_scale: 3}").find("duplicate key"), std::string::npos);
  EXPECT_NE(error_of("{mass_scale: [1, 50]}").find("'mass_scale[1]' = 50 is outside"), std::string::npos);
  EXPECT_NE(error_of("{mass_scale: []}").find("non-empty list"), std::string::npos);
  EXPECT_NE(error_of("{mass_scale: [1, x]}").find("'mass_scale[1]' must be a number"), std::string::npos);
  EXPECT_NE(error_of("{position_noise: -0.1}").find("outside"), std::string::npos);
  EXPECT_NE(error_of("{pos_gain: [1, 2]}").find(":3:21: 'pos_gain' must be a number"), std::string::npos)
      << error_of("{pos_gain: [1, 2]}");  // only the mismatch keys take lists
  EXPECT_NE(error_of("{mass_scale: 2, mass_scale.spread: [1, 2]}").find("not both"), std::string::npos);
  EXPECT_EQ(error_of("{mass_scale: {spread: [1, 2]}, linear_damping: [0, 1], force_limit_scale: 0.8}"), "");
}

TEST(Box2dMismatch, NominalKeysChangeNothing) {
  ParamSet p = physics_of("{mass_scale: 1, linear_damping: 0, angular_damping: 0, delay_steps: 0, position_noise: 0, "
                          "heading_noise: 0, force_limit_scale: 1}");
  EXPECT_EQ(xs_translating(p, 250), xs_translating(ParamSet{}, 250));
  Box2dDynamics a(def_of(20), p), b(def_of(20), ParamSet{});
  std::vector<VehicleState> s(2, VehicleState{2.5, 2.5, 0.0, 0.0, 0.0});
  s[1].x = 7.5;
  a.reset(s);
  b.reset(s);
  StateHasher ha, hb;
  a.hash_state(ha);
  b.hash_state(hb);
  EXPECT_EQ(ha.value(), hb.value());
}

TEST(Box2dMismatch, HeavierBodyAcceleratesAtTheSaturatedForceOverItsMass) {
  // The controller saturates at m*u_max*1.25 of the nominal mass m: a body of mass 2m gets 0.625 cells/s^2.
  const auto nominal = xs_translating(ParamSet{}, 20);
  const auto heavy = xs_translating(one("mass_scale", 2.0), 20);
  const double t = 0.2;
  EXPECT_NEAR(nominal.back() - 2.5, 0.5 * 1.0 * t * t, 2e-3);
  EXPECT_NEAR(heavy.back() - 2.5, 0.5 * 0.625 * t * t, 2e-3);
  // A weaker actuator (half the saturation) on the nominal body does the same.
  const auto weak = xs_translating(one("force_limit_scale", 0.5), 20);
  EXPECT_NEAR(weak.back() - 2.5, 0.5 * 0.625 * t * t, 2e-3);
}

TEST(Box2dMismatch, DelayedCommandsActThatManyStepsLate) {
  const auto nominal = xs_translating(ParamSet{}, 30);
  const auto late = xs_translating(one("delay_steps", 3.0), 30);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(late[k], 2.5) << k;  // nothing acts for 3 steps
  EXPECT_GT(late[3], 2.5);
  EXPECT_NEAR(late[3] - 2.5, nominal[0] - 2.5, 1e-6);  // then the first command
}

TEST(Box2dMismatch, DampingSlowsTheBody) {
  const auto nominal = xs_translating(ParamSet{}, 100);
  const auto damped = xs_translating(one("linear_damping", 2.0), 100);
  EXPECT_LT(damped.back(), nominal.back() - 1e-3);
}

TEST(Box2dMismatch, NoiseComesFromItsOwnSeededStreamAndIsHashed) {
  const ParamSet p = one("position_noise", 0.01);
  const auto a = xs_translating(p, 100, 1);
  EXPECT_EQ(a, xs_translating(p, 100, 1));
  EXPECT_NE(a, xs_translating(p, 100, 2));
  const auto clean = xs_translating(ParamSet{}, 100);
  double dev = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) dev = std::max(dev, std::abs(a[k] - clean[k]));
  EXPECT_GT(dev, 1e-4);  // the noise reaches the body through the feedback
  EXPECT_LT(dev, 0.05);
  // The stream's state is part of the backend's state: equal bodies, different streams, different hashes.
  DynamicsDef d1 = def_of(20), d2 = def_of(20);
  d2.seed = 2;
  Box2dDynamics b1(d1, p), b2(d2, p);
  const std::vector<VehicleState> s(1, VehicleState{2.5, 2.5, 0.0, 0.0, 0.0});
  b1.reset(s);
  b2.reset(s);
  StateHasher h1, h2;
  b1.hash_state(h1);
  b2.hash_state(h2);
  EXPECT_NE(h1.value(), h2.value());
}

TEST(Box2dMismatch, NoisyPoseIsFilteredWithOdometry) {
  // A one-cell translation and 1 s at rest (300 steps) with 0.01 cell of noise on every pose fix. The controller
  // steers by a complementary filter (odometry + pose_filter of each fix): the body stays far closer to the
  // noise-free run than when it steers by the raw fix (pose_filter 1), while moving and at rest.
  const auto clean = xs_translating(ParamSet{}, 300);
  auto worst = [&](const ParamSet& p) {
    double dev = 0.0;
    for (int seed = 1; seed <= 3; ++seed) {
      const auto x = xs_translating(p, 300, static_cast<std::uint64_t>(seed));
      for (std::size_t k = 0; k < x.size(); ++k) dev = std::max(dev, std::abs(x[k] - clean[k]));
    }
    return dev;
  };
  ParamSet filtered = one("position_noise", 0.01);
  ParamSet raw = filtered;
  raw.values["pose_filter"] = {1.0, 0, 0};
  const double f = worst(filtered), r = worst(raw);
  EXPECT_LT(f, 0.005) << "raw " << r;
  EXPECT_GT(r, 2.0 * f) << "the filter does not filter";
}

}  // namespace
}  // namespace hw
