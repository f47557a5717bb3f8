// Fleets on the classic 33x46 Kiva floor: every planner, 100 and 200 vehicles, zero safety violations;
// targets are endpoints, starts from home cells or free cells, nobody stands on a shelf.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"
#include "tests/sim/sim_test_util.hpp"

namespace hw {
namespace {

const std::string kKiva = std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/warehouse/kiva_33x46.yaml";

void run_fleet(const std::string& planner, int vehicles, bool unit_time, double seconds) {
  SCOPED_TRACE(planner + " with " + std::to_string(vehicles) + (unit_time ? " unit-time" : " full dynamics"));
  std::vector<Override> o = {{"planner.name", planner},
                             {"vehicles.count", std::to_string(vehicles)},
                             {"dynamics", "ideal"}};
  if (unit_time) o.push_back({"limits.accel", "inf"});
  const Scenario sc = load_scenario(kKiva, planner_catalog(), o);
  auto sim = make_simulator(sc);
  sim->run_until(seconds);
  const RunSummary s = sim->summary();
  EXPECT_EQ(s.safety.total(), 0);
  EXPECT_GT(s.missions_completed, 0);
  const Grid& g = sim->grid();
  for (std::size_t v = 0; v < sim->world().vehicles.size(); ++v) {
    const VehicleState& st = sim->world().states[v];
    ASSERT_FALSE(g.blocked(g.cell_at(st.x, st.y))) << "vehicle " << v << " on a shelf";
    const int t = g.index(sim->world().vehicles[v].target);
    ASSERT_NE(std::find(sc.endpoints.begin(), sc.endpoints.end(), t), sc.endpoints.end()) << "target not an endpoint";
  }
}

}  // namespace

TEST(WarehouseFleet, EveryPlannerWith100And200Vehicles) {
  for (const std::string& p : planner_names()) {
    for (int n : {100, 200}) run_fleet(p, n, false, 20.0);
  }
}

TEST(WarehouseFleet, UnitTimeFleets) {
  for (const std::string& p : planner_names()) run_fleet(p, 200, true, 20.0);
}

TEST(WarehouseFleet, ColumnLanePriorOutdeliversRowsAndColumnsAt100Vehicles) {
  // kiva_33x46_unit_time.yaml prices AHA's lane prior on the columns only (lane_cost 3, lane_cost_rows 0: the
  // aisles two-way). At 100 vehicles over 300 s (seed 1) that delivers 706 missions against 619 with the lanes on
  // rows and columns (lane_cost 2, its earlier setting): the aisles' one-way rows make vehicles drive round.
  auto missions = [](const std::vector<std::string>& sets) {
    RunOptions o;
    o.planner = "aha";
    o.vehicles = 100;
    o.duration = 300;
    o.seed = 1;
    o.sets = sets;
    auto sim = make_simulator(load_with_options(HIGHWAYS_SOURCE_DIR "/scenarios/warehouse/kiva_33x46_unit_time.yaml", o));
    sim->run_until(300.0);
    EXPECT_EQ(sim->summary().safety.total(), 0);
    return sim->summary().missions_completed;
  };
  const long cols = missions({});
  const long both = missions({"planner.aha.lane_cost=2", "planner.aha.lane_cost_rows=-1"});
  EXPECT_GT(cols, 1.08 * static_cast<double>(both)) << cols << " against " << both;
}

TEST(WarehouseFleet, StartsOnHomeCells) {
  const Scenario sc = load_scenario(kKiva, planner_catalog(), {{"missions.starts", "homes"}, {"vehicles.count", "192"}});
  auto sim = make_simulator(sc);
  const Grid& g = sim->grid();
  for (const VehicleState& s : sim->world().states) {
    const int c = g.index(g.cell_at(s.x, s.y));
    EXPECT_NE(std::find(sc.homes.begin(), sc.homes.end(), c), sc.homes.end());
  }
  sim->run_until(5.0);
  EXPECT_EQ(sim->summary().safety.total(), 0);
}

}  // namespace hw
