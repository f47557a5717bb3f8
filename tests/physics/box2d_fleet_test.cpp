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

namespace hw {
namespace {

// Issue 17 item 4: a fleet whose bodies are 1-2x heavier than the controller's model (one draw per vehicle) and
// whose commands act 2 physics steps late. With the robust settings (scenarios/mismatch/robust_20x20.yaml minus
// the sensor noise) it stays inside the envelope and clean; with the default gains and limits it is outside:
// the monitor reports an I2/I3 violation first, and Box2D the contacts that follow.
constexpr const char* kMismatchFleet =
    "grid: {size: 20, wrap: true}\nvehicles: {count: 100}\ndynamics: box2d\nplanner: {name: aha}\nseed: 3\n"
    "duration: 30\nmonitor: {margin: true}\n"
    "physics: {mass_scale: {spread: [1, 2]}, delay_steps: 2";
constexpr const char* kRobust =
    ", pos_gain: 100, vel_gain: 20, heading_gain: 100, heading_rate_gain: 20, force_margin: 1.5}\n"
    "limits: {u_max: 0.5, alpha_max: 3.141592653589793}\n";

TEST(Box2dFleetMismatch, RobustSettingsKeepAHeavyLateFleetClean) {
  const Scenario sc = parse_scenario(std::string(kMismatchFleet) + kRobust, "robust.yaml", planner_catalog());
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GE(s.min_margin_cells, 0.0);
  EXPECT_GT(s.missions_completed, 10) << "the fleet hardly moved: the test would prove nothing";
}

TEST(Box2dFleetMismatch, RobustSettingsWithSensorNoiseStayCleanAndKeepDelivering) {
  // The same heavy, late fleet reading its pose with 0.01 cell / 0.01 rad of noise: the filtered estimate and the
  // noise-scaled arrival tolerances keep it clean and delivering at most a third below the noise-free fleet.
  const std::string noisy = std::string(kMismatchFleet) + ", position_noise: 0.01, heading_noise: 0.01" + kRobust;
  const Scenario sc = parse_scenario(noisy, "noisy.yaml", planner_catalog());
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GE(s.min_margin_cells, 0.0);
  const Scenario quiet = parse_scenario(std::string(kMismatchFleet) + kRobust, "robust.yaml", planner_catalog());
  auto ref = make_simulator(quiet);
  ref->run_until(quiet.duration);
  EXPECT_GT(3 * s.missions_completed, 2 * ref->summary().missions_completed)
      << s.missions_completed << " missions with noise";
}

/// Simulated time at which the single vehicle of `yaml` completes its 4th mission, s (or the duration).
double time_of_fourth_mission(const std::string& yaml) {
  const Scenario sc = parse_scenario(yaml, "tour.yaml", planner_catalog());
  auto sim = make_simulator(sc);
  while (sim->world().vehicles[0].missions < 4 && sim->world().time < sc.duration) sim->step();
  return sim->world().time;
}

TEST(Box2dFleetMismatch, SensorNoiseDelaysNoLegEnd) {
  // One heavy, late vehicle touring a square (4 legs, 4 turns) with 0.01 cell / 0.01 rad of pose noise: the
  // arrival and rest tolerances follow the filtered estimate's spread, so each leg and turn ends about when the
  // noise-free one does (with the noise-free 1e-3 tolerances each waits for the jitter to pass inside them).
  const std::string tour =
      "grid: {size: 12, wrap: false}\nvehicles: {list: [{start: [2, 2], heading: H, targets: [[8, 2], [8, 8], "
      "[2, 8], [2, 2]]}]}\ndynamics: box2d\nplanner: {name: aha}\nseed: 5\nduration: 60\n"
      "physics: {mass_scale: 1.5, delay_steps: 2";
  const double quiet = time_of_fourth_mission(tour + kRobust);
  const double noisy = time_of_fourth_mission(tour + ", position_noise: 0.01, heading_noise: 0.01" + kRobust);
  EXPECT_LT(quiet, 50.0) << "the tour did not finish";
  EXPECT_LT(noisy, quiet + 0.5) << "noise-free " << quiet;
}

TEST(Box2dFleetMismatch, DefaultSettingsOutsideTheEnvelopeAreCaughtThenCollide) {
  const Scenario sc = parse_scenario(std::string(kMismatchFleet) + "}\n", "outside.yaml", planner_catalog());
  auto strict = make_simulator(sc);
  strict->set_strict(true);
  std::string first;
  try {
    strict->run_until(sc.duration);
  } catch (const SafetyAbort& e) {
    first = e.what();
  }
  EXPECT_TRUE(first.rfind("I2 violated", 0) == 0 || first.rfind("I3 violated", 0) == 0)
      << "the monitor, not a contact, must report first: " << first;
  auto sim = make_simulator(sc);
  sim->run_until(sc.duration);
  const RunSummary s = sim->summary();
  EXPECT_GT(s.safety.footprint_outside + s.safety.cannot_stop, 0);
  EXPECT_LT(s.min_margin_cells, 0.0);
  EXPECT_GT(s.safety.vehicle_contacts, 0) << "the violations led to no contact in 30 s";
}

}  // namespace
}  // namespace hw
