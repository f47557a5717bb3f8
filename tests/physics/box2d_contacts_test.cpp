// The Box2D backend's contact counting: in the plane, across the torus seam (the wrap-aware overlap test), with
// obstacles, in the step a touch begins (also when the hit vehicle sleeps), and rigid bodies that collide
// instead of passing through each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/box2d_contacts.hpp"
#include "physics/box2d_dynamics.hpp"
#include "src/core/limits.hpp"
#include "src/core/rng.hpp"
#include "tests/physics/box2d_test_util.hpp"

namespace hw {
namespace {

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

// scan_seam (the high edge sorted along the seam, binary-searched) against scan_seam_all_pairs (every pair of the
// two edges) on random crowds of vehicles near the seams and corners, with obstacles, on tori of 2 to 200 cells: the
// same touching pairs every time.
TEST(Box2dContacts, SortedSeamScanFindsTheSamePairsAsTestingEveryPair) {
  Rng rng(917);
  const Footprint fp;
  const float skin = b2_polygonRadius;
  long found = 0, corner = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int size = trial % 3 == 0 ? 200 : (trial % 3 == 1 ? 20 : 2 + static_cast<int>(rng.below(3)));
    const Grid grid(size, true);
    const double l = size;
    b2World world(b2Vec2(0.0f, 0.0f));
    auto coord = [&]() {
      switch (rng.below(3)) {
        case 0: return rng.uniform() * 1.2;
        case 1: return l - rng.uniform() * 1.2;
        default: return rng.uniform() * l;
      }
    };
    std::vector<b2Body*> bodies, obstacles;
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * fp.length) - skin, static_cast<float>(0.5 * fp.width) - skin);
    const int n = size == 200 ? 400 : 60;
    for (int i = 0; i < n; ++i) {
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.position.Set(static_cast<float>(coord()), static_cast<float>(coord()));
      for (float* c : {&bd.position.x, &bd.position.y})
        if (*c >= static_cast<float>(l)) *c = 0.0f;  // the backend keeps positions in [0, L)
      bd.angle = rng.below(3) == 0 ? static_cast<float>(rng.uniform() * 1.5707963267948966)
                                   : (rng.below(2) ? 0.0f : 1.5707964f);
      bd.userData.pointer = static_cast<std::uintptr_t>(i);
      b2Body* b = world.CreateBody(&bd);
      b->CreateFixture(&box, 1.0f);
      bodies.push_back(b);
    }
    b2PolygonShape cell;
    cell.SetAsBox(0.5f - skin, 0.5f - skin);
    for (int k = 0; k < 4 && size >= 4; ++k) {  // obstacles in edge cells
      const int i = rng.below(2) ? 0 : size - 1, j = static_cast<int>(rng.below(static_cast<std::uint64_t>(size)));
      b2BodyDef bd;
      bd.position.Set(static_cast<float>(k % 2 ? i : j) + 0.5f, static_cast<float>(k % 2 ? j : i) + 0.5f);
      bd.userData.pointer = kObstacleTag | static_cast<std::uintptr_t>(grid.index({k % 2 ? i : j, k % 2 ? j : i}));
      b2Body* b = world.CreateBody(&bd);
      b->CreateFixture(&cell, 0.0f);
      obstacles.push_back(b);
    }
    Box2dContactMonitor sorted(grid, fp.half_diagonal()), every(grid, fp.half_diagonal());
    sorted.set_obstacles(obstacles);
    every.set_obstacles(obstacles);
    sorted.scan_seam(bodies);
    sorted.finish_step();
    every.scan_seam_all_pairs(bodies);
    every.finish_step();
    ASSERT_EQ(sorted.touching(), every.touching()) << "trial " << trial << " on " << size << "x" << size;
    EXPECT_EQ(sorted.contacts(), every.contacts());
    EXPECT_EQ(sorted.obstacle_contacts(), every.obstacle_contacts());
    found += static_cast<long>(every.touching().size());
    for (std::uint64_t key : every.touching()) {  // a pair across a corner: far apart along both axes
      const b2Vec2 a = bodies[key >> 32]->GetPosition();
      const std::uint64_t hi = key & 0xffffffffu;
      if (hi & kObstacleTag) continue;
      const b2Vec2 b = bodies[hi]->GetPosition();
      if (std::abs(a.x - b.x) > 0.5 * l && std::abs(a.y - b.y) > 0.5 * l) ++corner;
    }
  }
  EXPECT_GT(found, 500);  // the crowds touch across the seams often
  EXPECT_GT(corner, 10);  // ... and across the corners, where the window wraps
}

}  // namespace
}  // namespace hw
