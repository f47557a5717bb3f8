// The platform view of a tiny explicit scenario: scene builder + renderer, checked pixel by pixel.
#include <gtest/gtest.h>

#include "planning/planner_factory.hpp"
#include "render/renderer.hpp"
#include "src/app/highway_map.hpp"
#include "src/app/scene_builder.hpp"
#include "src/app/setup.hpp"

namespace hw {
namespace {

// Vehicle 0 drives east from (1, 1) to (5, 1) on a 10x10 torus (4 cells east, 6 west); vehicle 1 stays at
// (5, 5) (empty target list).
constexpr const char* kTiny = R"(
grid: {size: 10, wrap: true}
dynamics: ideal
vehicles:
  list:
    - {start: [1, 1], heading: H, targets: [[5, 1]]}
    - {start: [5, 5], heading: V, targets: []}
duration: 20
)";

std::unique_ptr<Simulator> tiny_sim(double t) {
  auto sim = make_simulator(parse_scenario(kTiny, "tiny.yaml", planner_catalog()));
  sim->run_until(t);
  return sim;
}

bool greenish(Rgba c) { return c.g > c.r + 50 && c.g > c.b + 50; }

TEST(RenderScene, ReservedCellIsGreenVehicleHasItsColourEmptyCellIsBackground) {
  auto sim = tiny_sim(2.0);
  const SceneView view = build_scene(*sim);
  Renderer r(320, 320);
  const Image& img = r.draw(view);
  const FrameLayout l = r.layout(view);
  const Grid& g = sim->grid();
  // Vehicle centres have the vehicles' colours.
  for (int v = 0; v < 2; ++v) {
    const VehicleState& s = sim->world().states[v];
    EXPECT_EQ(img.at(static_cast<int>(l.px(s.x)), static_cast<int>(l.py(s.y))), vehicle_color(v)) << "vehicle " << v;
  }
  // A reserved cell ahead of vehicle 0 (not the cell it is in) is green at its centre.
  const Cell here = g.cell_at(sim->world().states[0].x, sim->world().states[0].y);
  int checked = 0;
  for (int c : sim->hub().reserved(0)) {
    const Cell cell = g.cell(c);
    if (cell == here || std::abs(g.idelta(here.i, cell.i)) < 1) continue;
    EXPECT_TRUE(greenish(img.at(l.centre_px(cell.i), l.centre_py(cell.j)))) << cell.i << "," << cell.j;
    ++checked;
  }
  EXPECT_GE(checked, 1) << "vehicle 0 should hold cells ahead of it while driving";
  // A cell nobody uses is background; vehicle 0's target cell has an outline in its colour.
  EXPECT_EQ(img.at(l.centre_px(2), l.centre_py(6)), kBackground);
  ASSERT_EQ(view.targets.size(), 1u);
  EXPECT_EQ(view.targets[0].i, 5);
  EXPECT_EQ(img.at(static_cast<int>(l.px(5.5)), static_cast<int>(l.py(1.08))), vehicle_color(0));
  // Its trajectory runs from its position to the target centre.
  ASSERT_EQ(view.paths.size(), 1u);
  EXPECT_DOUBLE_EQ(view.paths[0].points.back().x, 5.5);
  EXPECT_DOUBLE_EQ(view.paths[0].points.back().y, 1.5);
  EXPECT_NEAR(view.paths[0].points.front().x, sim->world().states[0].x, 1e-12);
}

TEST(RenderScene, TheRogueVehicleBreakingAnInvariantIsFlaggedAndNamedInTheOverlay) {
  auto sim = make_simulator(parse_scenario(std::string(kTiny) + "faults:\n  rogue: [{vehicle: 0, at: 0, kind: stuck_throttle}]\n",
                                           "tiny.yaml", planner_catalog()));
  sim->run_until(5.5);  // past its target (5, 1), beyond the cells it reserved
  ASSERT_GT(sim->world().safety.cannot_stop, 0);
  const SceneView view = build_scene(*sim);
  EXPECT_TRUE(view.vehicles[0].violating);
  EXPECT_FALSE(view.vehicles[1].violating);
  EXPECT_EQ(view.overlay.back(), "red outline: I2/I3 violated by vehicle(s) 0");
  const SceneView safe = build_scene(*tiny_sim(5.5));
  EXPECT_FALSE(safe.vehicles[0].violating);
  EXPECT_EQ(safe.overlay.size(), 2u);
}

TEST(RenderScene, VehicleColoursDifferAndAreNotReservationGreen) {
  for (int v = 0; v < 200; ++v) {
    EXPECT_FALSE(greenish(vehicle_color(v))) << v;
    if (v > 0) {
      EXPECT_NE(vehicle_color(v), vehicle_color(v - 1));
    }
  }
}

TEST(HighwayMapTest, EastboundVehicleMakesItsRowOneWayEast) {
  auto sim = make_simulator(parse_scenario(kTiny, "tiny.yaml", planner_catalog()));
  HighwayMap map(10, 10);
  while (sim->world().time < 8.0) {
    sim->step();
    map.sample(*sim, sim->scenario().dt);
  }
  const Grid& g = sim->grid();
  for (int i = 2; i <= 4; ++i) {
    const int c = g.index({i, 1});
    EXPECT_EQ(map.dominant(c), Dir::E) << i;
    EXPECT_NEAR(map.net(c), 1.0, 0.05) << "one cell crossed once, cells";
    EXPECT_EQ(map.flow(c, Dir::W), 0.0);
  }
  EXPECT_EQ(map.net(g.index({2, 6})), 0.0);
  EXPECT_NEAR(map.one_wayness(), 1.0, 1e-12);
  EXPECT_NEAR(map.seconds(), 8.0, 1e-6);
  const SceneView v = map.view(true, {"title"});
  bool found = false;
  for (const SceneCellFill& f : v.fills)
    if (f.i == 3 && f.j == 1) found = (f.color.r > f.color.b);  // east is orange
  EXPECT_TRUE(found);
  map.clear();
  EXPECT_EQ(map.net(g.index({3, 1})), 0.0);
}

}  // namespace
}  // namespace hw
