// The soak (`make soak`, not in the default suite): scenarios/soak.yaml for its full hour, or for the first
// HIGHWAYS_SOAK_SECONDS simulated seconds (`make soak SOAK_SECONDS=300`, as CI runs it). Zero violations, zero
// contacts, and at least one completed mission in every 60-second window. Skipped unless HIGHWAYS_SOAK=1.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"

namespace hw {

TEST(Soak, OneHourDenseFleetWithFaults) {
  if (!std::getenv("HIGHWAYS_SOAK")) GTEST_SKIP() << "set HIGHWAYS_SOAK=1 (make soak) to run the one-hour soak";
  const auto path = std::filesystem::path(HIGHWAYS_SOURCE_DIR) / "scenarios" / "soak.yaml";
  const Scenario sc = load_scenario(path.string(), planner_catalog());
  double duration = sc.duration;  // s
  if (const char* secs = std::getenv("HIGHWAYS_SOAK_SECONDS")) {
    duration = std::stod(secs);
    ASSERT_TRUE(duration >= 60.0 && duration <= sc.duration) << "HIGHWAYS_SOAK_SECONDS=" << secs << ": want 60.."
                                                             << sc.duration;
  }
  auto sim = make_simulator(sc);
  const auto t0 = std::chrono::steady_clock::now();
  long last_missions = 0;
  for (double t = 60.0; t <= duration + 1e-9; t += 60.0) {
    sim->run_until(t);
    const RunSummary s = sim->summary();
    EXPECT_GT(s.missions_completed, last_missions) << "no mission completed in the window ending at " << t << " s";
    last_missions = s.missions_completed;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "soak: t=%5.0f s  missions %6ld  faults %6ld  violations %ld  contacts %ld  wall %.0f s\n", t,
                 s.missions_completed, s.faults_injected, s.safety.total() - s.safety.vehicle_contacts,
                 s.safety.vehicle_contacts, wall);
  }
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.reservation_overlaps, 0);
  EXPECT_EQ(s.safety.footprint_outside, 0);
  EXPECT_EQ(s.safety.cannot_stop, 0);
  EXPECT_EQ(s.safety.vehicle_contacts, 0);
  EXPECT_GT(s.faults_injected, 0);
  std::fprintf(stderr, "soak: %.0f s simulated, %ld missions, %ld faults injected, avg speed %.3f cells/s\n",
               s.sim_time_s, s.missions_completed, s.faults_injected, s.avg_speed);
}

}  // namespace hw
