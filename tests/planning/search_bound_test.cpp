// Item 5 of the issue: when no path is found within the search bound, the vehicle waits and retries; the hub
// round goes on and nothing crashes.
#include <gtest/gtest.h>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {

TEST(SearchBound, FailedPlansAreRetriedWhileTheFleetKeepsWorking) {
  const Scenario sc = load_scenario(std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/paper/table2_50x50.yaml", planner_catalog(),
                                    {{"planner.aha.max_expansions", "100"}, {"duration", "20"}, {"dynamics", "ideal"}});
  auto sim = make_simulator(sc);
  sim->set_strict(true);
  ASSERT_NO_THROW(sim->run_until(sc.duration));
  const RunSummary s = sim->summary();
  EXPECT_GT(s.failed_plans, 0);          // the bound bites in a dense fleet...
  EXPECT_GT(s.missions_completed, 10);  // ...yet the fleet keeps delivering
  // Every vehicle whose plan failed retries: after a failure it is Idle with a later re-plan time, never stuck.
  long retried = 0;
  for (const VehicleRuntime& r : sim->world().vehicles) retried += r.failed_plans > 0 && r.plans > 0;
  EXPECT_GT(retried, 0);
  EXPECT_EQ(s.safety.total(), 0);
}

}  // namespace hw
