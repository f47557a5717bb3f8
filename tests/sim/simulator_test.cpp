// The simulator's loop: hub rounds every hub period, the timeline's sampling period, the progress callback.
#include <gtest/gtest.h>

#include "physics/ideal_dynamics.hpp"
#include "planning/planner_factory.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

constexpr const char* kFleet = R"(
grid: {size: 12}
dynamics: ideal
vehicles: {count: 10}
hub: {period: 0.2}
monitor: {timeline_period: 2}
seed: 5
duration: 10
)";

/// Ideal dynamics that report one vehicle-obstacle contact from physics step `from` on (a stand-in for a Box2D
/// touch, which the hub's design otherwise prevents).
class ContactFromStep final : public Dynamics {
 public:
  ContactFromStep(const DynamicsDef& def, long from) : ideal_(def), from_(from) {}
  std::string_view name() const override { return "contact_from_step"; }
  void reset(std::span<const VehicleState> initial) override { ideal_.reset(initial); }
  void step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) override {
    ideal_.step(goals, dt, states);
    ++steps_;
  }
  long obstacle_contacts() const override { return steps_ >= from_ ? 1 : 0; }

 private:
  IdealDynamics ideal_;
  long from_;
  long steps_ = 0;
};

}  // namespace

TEST(Simulator, TheTimelineCountsAContactOfTheSampledStep) {
  const Scenario sc = parse_scenario(kFleet, "<test>", planner_catalog());
  PlannerOptions opt;
  auto planner = make_planner(sc, opt);
  DynamicsDef def;
  def.grid = sc.make_grid();
  def.limits = sc.limits;
  def.footprint = sc.footprint;
  def.dt = sc.dt;
  Simulator sim(sc, std::move(planner), opt, std::make_unique<ContactFromStep>(def, 200));  // from t = 2 s
  sim.run_until(4.0);
  const auto& tl = sim.world().timeline;
  ASSERT_EQ(tl.size(), 2u);
  EXPECT_EQ(tl[0].violations, 1) << "the sample at t = 2 s must count the contact that began in that step";
  EXPECT_EQ(tl[1].violations, 1);
  EXPECT_EQ(sim.summary().safety.obstacle_contacts, 1);
}

TEST(Simulator, HoldsAHubRoundEveryHubPeriod) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(1.0);  // 100 steps of 0.01 s; rounds at steps 0, 20, 40, 60, 80
  EXPECT_EQ(sim->world().round, 5);
  EXPECT_EQ(sim->world().step, 100);
  EXPECT_DOUBLE_EQ(sim->world().time, 1.0);
  sim->step();
  EXPECT_EQ(sim->world().round, 6);  // step 100 starts with a round
}

TEST(Simulator, SamplesTheTimelineEveryTimelinePeriod) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(10.0);
  const auto& tl = sim->world().timeline;
  ASSERT_EQ(tl.size(), 5u);
  for (std::size_t k = 0; k < tl.size(); ++k) EXPECT_NEAR(tl[k].t, 2.0 * (k + 1), 1e-9);
  EXPECT_EQ(tl.back().missions, sim->summary().missions_completed);
  EXPECT_EQ(tl.back().active, 10);
}

TEST(Simulator, CallsProgressEveryThousandSteps) {
  auto sim = test::sim_from_yaml(kFleet);
  int calls = 0;
  double last = 0.0;
  sim->run_until(25.0, [&](const Simulator& s) {
    ++calls;
    last = s.world().time;
  });
  EXPECT_EQ(calls, 2);
  EXPECT_DOUBLE_EQ(last, 20.0);
}

TEST(Simulator, SummaryAddsUpTheVehicles) {
  auto sim = test::sim_from_yaml(kFleet);
  sim->run_until(10.0);
  const RunSummary s = sim->summary();
  long missions = 0, plans = 0;
  double dist = 0.0, time = 0.0;
  for (const VehicleRuntime& r : sim->world().vehicles) {
    missions += r.missions;
    plans += r.plans;
    dist += r.active_distance;
    time += r.active_time;
  }
  EXPECT_GT(missions, 0);
  EXPECT_EQ(s.missions_completed, missions);
  EXPECT_EQ(s.plans, plans);
  EXPECT_DOUBLE_EQ(s.avg_speed, dist / time);
  EXPECT_DOUBLE_EQ(s.throughput, missions / 10.0);
}

// plan_time_mean_us is per planner call: stall-priority pushes count in `plans` (they are adopted like plans) but
// call no planner, so they must not dilute the mean. A crowded Kiva floor pushes within a minute.
TEST(Simulator, PlanTimeMeanIsPerPlannerCallNotPerAdoptedPlan) {
  auto sim = test::sim_from_yaml(R"(
map:
  warehouse: {shelf_rows: 8, blocks: 3, block_length: 10, home_pairs: 2}
missions: {targets: endpoints, starts: free}
vehicles: {count: 100}
limits: {v_max: 1, accel: inf}
dynamics: ideal
planner: {name: aha}
seed: 1
duration: 60
)");
  sim->run_until(60.0);
  const RunSummary s = sim->summary();
  const WorldState& w = sim->world();
  ASSERT_GT(w.planner_calls, 0);
  EXPECT_LT(w.planner_calls, s.plans + s.failed_plans);  // some plans were pushes
  EXPECT_EQ(s.planner_calls, w.planner_calls);
  EXPECT_NEAR(s.plan_time_mean_us * static_cast<double>(s.planner_calls), w.plan_time_total_us,
              1e-9 * w.plan_time_total_us);
}

}  // namespace hw
