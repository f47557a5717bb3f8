// Every file under scenarios/ loads and runs briefly (ideal dynamics unless it sets Box2D parameters, a few
// simulated seconds). Scenarios with rogue
// vehicles (`faults.rogue`, scenarios/faults/) run to their end instead and must break the invariants.
#include <gtest/gtest.h>

#include <filesystem>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {

TEST(ScenariosSmoke, EveryScenarioFileLoadsAndRuns) {
  namespace fs = std::filesystem;
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(HIGHWAYS_SOURCE_DIR) / "scenarios")) {
    if (!e.is_regular_file() || (e.path().extension() != ".yaml" && e.path().extension() != ".yml")) continue;
    SCOPED_TRACE(e.path().string());
    // Sweep files are not scenarios: they name a base scenario.
    if (e.path().filename().string().find("sweep") != std::string::npos) continue;
    ++count;
    try {
      // Scenarios that give the Box2D backend parameters (scenarios/mismatch/) keep their backend.
      const bool box2d_keys = !load_scenario(e.path().string(), planner_catalog()).physics.values.empty();
      const Scenario sc = box2d_keys ? load_scenario(e.path().string(), planner_catalog(), {{"duration", "3"}})
                                     : load_scenario(e.path().string(), planner_catalog(), {{"dynamics", "ideal"}});
      auto sim = make_simulator(sc);
      if (box2d_keys) {  // model-mismatch experiments: some are outside the envelope on purpose (docs/dynamics.md)
        sim->run_until(std::min(sc.duration, 3.0));
        EXPECT_NEAR(sim->summary().sim_time_s, std::min(sc.duration, 3.0), 1e-9);
        continue;
      }
      if (!sc.faults.rogue.empty()) {
        sim->run_until(sc.duration);
        EXPECT_GT(sim->summary().safety.footprint_outside + sim->summary().safety.cannot_stop, 0)
            << "a rogue vehicle broke neither I2 nor I3";
        continue;
      }
      sim->set_strict(true);
      sim->run_until(std::min(sc.duration, 3.0));
      EXPECT_EQ(sim->summary().safety.total(), 0);
    } catch (const std::exception& ex) {
      ADD_FAILURE() << ex.what();
    }
  }
  EXPECT_GE(count, 1);
}

}  // namespace hw
