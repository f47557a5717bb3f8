// The final-state hash covers the whole mutable state: each test changes one piece of state that the old hash
// left out and checks that the hash sees it.
#include <gtest/gtest.h>

#include "physics/box2d_dynamics.hpp"
#include "src/sim/state_hash.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

constexpr const char* kFleet = R"(
grid: {size: 12}
dynamics: ideal
vehicles: {count: 20}
planner: {name: astar, congestion: {enabled: true}}
faults: {hub_delay_rounds: 2, lost_grant: 0.1}
seed: 11
duration: 10
)";

}  // namespace

TEST(StateHash, ACopyOfTheStateHashesTheSame) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  const WorldState copy = sim->world();
  EXPECT_EQ(state_hash(copy, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesTheRogueStateOnlyWhenRoguesAreConfigured) {
  auto sim = test::sim_from_yaml(std::string(kFleet) + "  # (the faults line above is replaced)\n",
                                 {{"faults.rogue", "[{vehicle: 0, at: 1, kind: no_brakes}]"}});
  sim->run_until(3.0);
  ASSERT_EQ(sim->world().rogue.size(), 20u);
  WorldState w = sim->world();
  w.rogue[0].brake_fraction = 0.5;
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
  w = sim->world();
  w.rogue[5].kind = RogueKind::StuckThrottle;
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
  auto plain = test::sim_from_yaml(kFleet);
  plain->run_until(3.0);
  EXPECT_TRUE(plain->world().rogue.empty());  // nothing extra hashed: default runs hash as before
}

TEST(StateHash, SeesTheMissionStream) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  WorldState w = sim->world();
  w.rng.next();
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesTheFaultStream) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  WorldState w = sim->world();
  w.fault_rng.next();
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesEachStallField) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  const std::uint64_t h = state_hash(*sim);
  auto changed = [&](auto&& edit) {
    WorldState w = sim->world();
    edit(w.vehicles[3]);
    return state_hash(w, sim->dynamics()) != h;
  };
  EXPECT_TRUE(changed([](VehicleRuntime& r) { r.push_plans = r.plans; }));
  EXPECT_TRUE(changed([](VehicleRuntime& r) { r.release_wait_of = 1.0; }));
  EXPECT_TRUE(changed([](VehicleRuntime& r) { r.release_best += 1; }));
  EXPECT_TRUE(changed([](VehicleRuntime& r) { r.release_since += 0.5; }));
  EXPECT_TRUE(changed([](VehicleRuntime& r) { r.driving_back = !r.driving_back; }));
  EXPECT_TRUE(changed([](VehicleRuntime& r) { r.group_seeded_at = 2.0; }));
}

TEST(StateHash, SeesOneCongestionLevel) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  WorldState w = sim->world();
  w.hub.congestion_mut()[0] += 0.25;
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesThePendingRequestsOfTheLateHub) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  WorldState w = sim->world();
  ASSERT_FALSE(w.pending.empty()) << "the late hub should have requests in flight";
  w.pending.back().due_round += 1;
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesTheLongestWait) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  const std::uint64_t h = state_hash(*sim);
  for (int k = 0; k < 3; ++k) {
    WorldState w = sim->world();
    if (k == 0) w.no_progress_max_s += 1.0;
    if (k == 1) w.no_progress_max_vehicle += 1;
    if (k == 2) w.no_progress_max_at_s += 1.0;
    EXPECT_NE(state_hash(w, sim->dynamics()), h) << "field " << k;
  }
}

TEST(StateHash, SeesTheMissionClock) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  const std::uint64_t h = state_hash(*sim);
  for (int k = 0; k < 5; ++k) {
    WorldState w = sim->world();
    if (k == 0) w.mission_time_max_s += 1.0;
    if (k == 1) w.mission_time_max_vehicle += 1;
    if (k == 2) w.mission_time_max_at_s += 1.0;
    if (k == 3) w.vehicles[2].mission_since += 1.0;
    if (k == 4) w.vehicles[2].progress_cell += 1;  // the stall detector's cell of its last progress
    EXPECT_NE(state_hash(w, sim->dynamics()), h) << "field " << k;
  }
}

TEST(StateHash, SeesAPublishOffset) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  WorldState w = sim->world();
  w.pub_offset[3] += 1;
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesTheOrderOfTheSpaceTimeIndex) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(3.0);
  WorldState w = sim->world();
  // Publishing a vehicle's trajectory again leaves every published trajectory as it was but moves its stays behind
  // the other vehicles' in each cell it shares with them (AHA and WHCA read the stays in that order).
  const Grid& g = sim->grid();
  int v = -1;
  for (int c = 0; c < g.cells() && v < 0; ++c) {
    const auto stays = w.hub.index().stays(c);
    if (stays.size() >= 2 && stays.front().vehicle != stays.back().vehicle) v = stays.front().vehicle;
  }
  ASSERT_GE(v, 0) << "some cell of the index should hold the stays of two vehicles";
  const Trajectory same = w.hub.trajectory(v);
  w.hub.publish(v, same);
  EXPECT_NE(state_hash(w, sim->dynamics()), state_hash(*sim));
}

TEST(StateHash, SeesOneBox2dBodysVelocity) {
  DynamicsDef def;
  def.grid = Grid(10, true);
  const std::vector<VehicleState> start = {{2.5, 2.5, 0.0, 0.0, 0.0}, {6.5, 6.5, 0.0, 0.0, 0.0}};
  Box2dDynamics a(def, ParamSet{});
  Box2dDynamics b(def, ParamSet{});
  a.reset(start);
  b.reset(start);
  StateHasher ha, hb;
  a.hash_state(ha);
  b.hash_state(hb);
  ASSERT_EQ(ha.value(), hb.value());
  b.set_body_velocity_for_test(1, 0.0, 0.0, 1e-3);  // only the body, not its tracking reference
  StateHasher hb2;
  b.hash_state(hb2);
  EXPECT_NE(hb2.value(), ha.value());
}

TEST(StateHash, SeesTheBox2dBodiesThroughTheSimulatorHash) {
  auto a = test::sim_from_yaml(kFleet, {{"dynamics", "box2d"}});
  a->run_until(1.0);
  DynamicsDef def;
  def.grid = a->grid();
  Box2dDynamics other(def, ParamSet{});  // same world state, a backend whose bodies are elsewhere
  other.reset(std::vector<VehicleState>(a->world().states.size()));
  EXPECT_NE(state_hash(a->world(), other), state_hash(*a));
}

}  // namespace hw
