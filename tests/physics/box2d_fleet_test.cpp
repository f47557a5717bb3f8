// Fleets on the Box2D backend (20x20 torus, densities 0.25 and 0.5, 200 s): no contacts, no violations of
// the reservation invariants checked on the rigid bodies' poses, and the fleet gets work done.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {
namespace {

void run_fleet(int vehicles) {
  const std::string yaml = "grid: {size: 20, wrap: true}\nvehicles: {count: " + std::to_string(vehicles) +
                           "}\ndynamics: box2d\nplanner: {name: aha}\nseed: 7\nduration: 200\n";
  const Scenario sc = parse_scenario(yaml, "fleet.yaml", planner_catalog());
  auto sim = make_simulator(sc);
  ASSERT_EQ(sim->dynamics().name(), "box2d");
  sim->run_until(sc.duration);
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.vehicle_contacts, 0);
  EXPECT_EQ(s.safety.reservation_overlaps, 0);
  EXPECT_EQ(s.safety.footprint_outside, 0);
  EXPECT_EQ(s.safety.cannot_stop, 0);
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GT(s.missions_completed, vehicles / 10) << "the fleet hardly moved: the test would prove nothing";
  EXPECT_NEAR(s.sim_time_s, 200.0, 1e-9);
}

TEST(Box2dFleet, Density025For200sHasNoContactsOrViolations) { run_fleet(100); }

TEST(Box2dFleet, Density05For200sHasNoContactsOrViolations) { run_fleet(200); }

}  // namespace
}  // namespace hw
