// The mission log (src/app/mission_log.*, `run --missions FILE`): free-flow times over (cell, orientation), per-
// mission time accounting, and that observing a run does not change it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "src/app/mission_log.hpp"
#include "src/sim/state_hash.hpp"
#include "tests/app/cli_util.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {

TEST(FreeFlowSteps, MovesBothWaysAlongTheAxisAndTurnsInPlace) {
  const Grid g(6, 5, false, {});
  EXPECT_EQ(free_flow_steps(g, {{0, 0}, Orient::H}, {0, 0}), 0);
  EXPECT_EQ(free_flow_steps(g, {{0, 0}, Orient::H}, {3, 0}), 3);
  EXPECT_EQ(free_flow_steps(g, {{4, 0}, Orient::H}, {1, 0}), 3);  // backwards along the axis, no turn
  EXPECT_EQ(free_flow_steps(g, {{0, 0}, Orient::H}, {0, 3}), 4);  // a turn, then 3 cells
  EXPECT_EQ(free_flow_steps(g, {{0, 4}, Orient::V}, {0, 1}), 3);
  EXPECT_EQ(free_flow_steps(g, {{0, 0}, Orient::H}, {2, 2}), 5);  // 2 + turn + 2
  EXPECT_EQ(free_flow_steps(g, {{0, 0}, Orient::V}, {2, 2}), 5);
}

TEST(FreeFlowSteps, GoesRoundObstaclesAndWrapsOnATorus) {
  // 5 x 3 bounded, column 2 blocked but for its top cell: from [0,0] to [4,0] via row 2.
  std::vector<std::uint8_t> blocked(15, 0);
  blocked[0 * 5 + 2] = blocked[1 * 5 + 2] = 1;
  const Grid g(5, 3, false, blocked);
  EXPECT_EQ(free_flow_steps(g, {{0, 0}, Orient::H}, {4, 0}), 1 + 2 + 1 + 4 + 1 + 2);  // turn up, along, turn down
  blocked[2 * 5 + 2] = 1;  // the whole column: unreachable
  const Grid cut(5, 3, false, blocked);
  EXPECT_EQ(free_flow_steps(cut, {{0, 0}, Orient::H}, {4, 0}), -1);
  const Grid torus(10, true, {});
  EXPECT_EQ(free_flow_steps(torus, {{0, 0}, Orient::H}, {9, 0}), 1);
  EXPECT_EQ(free_flow_steps(torus, {{0, 0}, Orient::H}, {0, 8}), 3);
}

namespace {

// Unit time on a bounded floor with obstacles.
const char* kUnitTime = R"(
grid: {size: 10, wrap: false, obstacles: [[3, 3], [3, 4], [3, 5], [4, 3], [6, 6], [6, 7], [7, 6]]}
limits: {v_max: 1, accel: inf}
dynamics: ideal
vehicles: {count: 12}
planner: {name: aha}
seed: 7
duration: 120
)";

}  // namespace

TEST(MissionLog, ObservingDoesNotChangeTheRunAndAccountsForEveryMission) {
  auto plain = test::sim_from_yaml(kUnitTime);
  plain->run_until(120.0);
  auto logged = test::sim_from_yaml(kUnitTime);
  MissionLog log(*logged);
  while (logged->world().step < std::lround(120.0 / logged->scenario().dt)) {
    logged->step();
    log.observe(*logged);
  }
  EXPECT_EQ(state_hash(*logged), state_hash(*plain));
  const auto& recs = log.records();
  ASSERT_EQ(static_cast<long>(recs.size()), plain->summary().missions_completed);
  ASSERT_GT(recs.size(), 20u);
  std::vector<const MissionRecord*> last(12, nullptr);
  for (const MissionRecord& m : recs) {
    const double t = m.end_s - m.start_s;
    // Every step of the mission is counted in exactly one of the five parts (the completing step's remainder, at
    // most dt, goes to the mission it ends).
    EXPECT_NEAR(m.moving_s + m.turning_s + m.idle_s + m.waiting_s + m.blocked_s, t, 0.011) << m.vehicle;
    ASSERT_GE(m.free_flow_steps, 1);
    // (a leg's last physics step, where it comes to rest, counts as standing: up to dt per leg)
    EXPECT_GE(m.moving_s + m.turning_s + 0.15, m.free_flow_steps) << "faster than free flow, vehicle " << m.vehicle;
    EXPECT_NEAR(m.cells, m.moving_s, 0.06 + 0.011 * m.free_flow_steps);  // 1 cell/s when moving
    if (const MissionRecord* p = last[m.vehicle]) {
      EXPECT_EQ(m.from.cell, p->target);  // the next mission starts where the last one ended, when it ended
      EXPECT_DOUBLE_EQ(m.start_s, p->end_s);
    }
    last[m.vehicle] = &m;
  }
}

TEST(MissionLog, ALoneVehicleNeedsExactlyItsFreeFlowTime) {
  // Plain A* alone in unit time takes a fastest route: every mission lasts free_flow_steps seconds.
  auto sim = test::sim_from_yaml(kUnitTime, {{"vehicles.count", "1"}, {"planner.name", "astar"},
                                             {"duration", "400"}});
  MissionLog log(*sim);
  while (sim->world().step < std::lround(400.0 / sim->scenario().dt)) {
    sim->step();
    log.observe(*sim);
  }
  ASSERT_GT(log.records().size(), 20u);
  for (const MissionRecord& m : log.records())
    EXPECT_NEAR(m.end_s - m.start_s, m.free_flow_steps, 0.05) << "mission from [" << m.from.cell.i << ","
                                                              << m.from.cell.j << "] to [" << m.target.i << ","
                                                              << m.target.j << "]";
}

TEST(MissionLog, RunWritesTheCsv) {
  const auto dir = test::temp_dir("mission_log_cli");
  test::write(dir / "s.yaml", kUnitTime);
  const auto r = test::highways("run " + (dir / "s.yaml").string() + " --quiet --duration 40 --json " +
                                (dir / "r.json").string() + " --missions " + (dir / "m.csv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = test::slurp(dir / "m.csv");
  EXPECT_EQ(csv.rfind("vehicle,start_s,end_s,from_i,from_j,from_r,target_i,target_j,free_flow_steps,", 0), 0u);
  const auto j = nlohmann::json::parse(test::slurp(dir / "r.json"));
  const long lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines - 1, j["missions_completed"].get<long>());
}

}  // namespace hw
