// Every file under scenarios/ loads and runs briefly (ideal dynamics, a few simulated seconds). Scenarios with rogue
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
      const Scenario sc = load_scenario(e.path().string(), planner_catalog(), {{"dynamics", "ideal"}});
      auto sim = make_simulator(sc);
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
