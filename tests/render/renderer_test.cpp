// Pixel tests of the OSMesa renderer on hand-made scenes.
#include "render/renderer.hpp"

#include <gtest/gtest.h>

namespace hw {
namespace {

constexpr Rgba kRed{200, 30, 40, 255};
constexpr Rgba kBlue{20, 40, 210, 255};

bool greenish(Rgba c) { return c.g > c.r + 50 && c.g > c.b + 50; }

SceneView base_scene(int L = 10) {
  SceneView v;
  v.width = L;
  v.height = L;
  v.wrap = true;
  v.reserved.assign(L * L, 0);
  v.blocked.assign(L * L, 0);
  return v;
}

SceneVehicle vehicle_at(double x, double y, Rgba c) {
  SceneVehicle sv;
  sv.x = x;
  sv.y = y;
  sv.color = c;
  return sv;
}

Rgba cell_centre(const Renderer& r, const Image& img, const SceneView& v, int i, int j) {
  const FrameLayout l = r.layout(v);
  return img.at(l.centre_px(i), l.centre_py(j));
}

TEST(Renderer, ReservedVehicleEmptyBlockedAndTargetPixels) {
  SceneView v = base_scene();
  v.reserved[3 * 10 + 2] = 1;                   // cell (2, 3)
  v.blocked[8 * 10 + 1] = 1;                    // cell (1, 8)
  v.vehicles.push_back(vehicle_at(2.5, 7.5, kRed));  // cell (2, 7), near the top of the picture
  v.targets.push_back({7, 6, kBlue});
  Renderer r(256, 256);
  const Image& img = r.draw(v);
  ASSERT_EQ(img.width, 256);
  ASSERT_EQ(img.rgba.size(), 256u * 256u * 4u);
  EXPECT_TRUE(greenish(cell_centre(r, img, v, 2, 3)));
  EXPECT_EQ(cell_centre(r, img, v, 2, 7), kRed);
  EXPECT_EQ(cell_centre(r, img, v, 2, 2), kBackground);  // the mirror image of the vehicle's cell: y is not flipped
  EXPECT_EQ(cell_centre(r, img, v, 8, 1), kBackground);
  EXPECT_EQ(cell_centre(r, img, v, 1, 8), kBlocked);
  // Target: the centre stays empty, the outline near the cell's edge has the target colour.
  const FrameLayout l = r.layout(v);
  EXPECT_EQ(cell_centre(r, img, v, 7, 6), kBackground);
  EXPECT_EQ(img.at(static_cast<int>(l.px(7.5)), static_cast<int>(l.py(6.08))), kBlue);
  // The vehicle is in the upper half of the frame (cell y grows upwards, pixel y downwards).
  EXPECT_LT(l.centre_py(7), img.height / 2);
}

TEST(Renderer, TorusRepeatsObjectsAcrossTheSeamButABoundedGridDoesNot) {
  SceneView v = base_scene();
  v.vehicles.push_back(vehicle_at(0.1, 4.5, kRed));  // straddles the left edge
  Renderer r(200, 200);
  const FrameLayout l = r.layout(v);
  const int right_x = static_cast<int>(l.px(9.85)), row = l.centre_py(4);
  EXPECT_EQ(r.draw(v).at(right_x, row), kRed);
  v.wrap = false;
  EXPECT_EQ(r.draw(v).at(right_x, row), kBackground);
}

/// Vertical extent (pixels) of the trajectory line crossing column x of the frame.
int line_thickness(const Image& img, int x) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    if (img.at(x, y) == kTrajectory) ++n;
  return n;
}

TEST(Renderer, LineThicknessGrowsWithTheNumberOfTrajectoriesThroughACell) {
  auto scene = [](int paths) {
    SceneView v = base_scene(20);
    for (int p = 0; p < paths; ++p) {
      ScenePolyline pl;
      pl.color = kTrajectory;
      pl.points = {{2.5, 10.5}, {12.5, 10.5}};
      v.paths.push_back(pl);
    }
    return v;
  };
  Renderer r(1024, 1024);
  const SceneView one = scene(2), four = scene(8);  // 2 and 8 trajectories: widths above the 1.5-pixel minimum
  const int x = static_cast<int>(r.layout(one).px(6.3));
  const int t1 = line_thickness(r.draw(one), x);
  const int t4 = line_thickness(r.draw(four), x);
  EXPECT_GE(t1, 1);
  EXPECT_GE(t4, 3 * t1);
  EXPECT_LE(t4, 5 * t1 + 1);
  // Nothing is drawn beyond the end of the path apart from the arrowhead.
  EXPECT_EQ(line_thickness(r.draw(four), static_cast<int>(r.layout(one).px(15.5))), 0);
}

TEST(Renderer, OverlayTextIsDrawnInTheBandAboveTheGrid) {
  SceneView v = base_scene();
  Renderer r(256, 256);
  auto dark_in_band = [&](const Image& img) {
    int n = 0;
    const FrameLayout l = r.layout(v);
    for (int y = 0; y < static_cast<int>(l.band); ++y)
      for (int x = 0; x < img.width; ++x)
        if (img.at(x, y) == kText) ++n;
    return n;
  };
  EXPECT_EQ(dark_in_band(r.draw(v)), 0);
  v.overlay = {"t = 1.00 s"};
  EXPECT_GT(dark_in_band(r.draw(v)), 20);
}

TEST(Renderer, FrontMarkIsAtTheFrontEnd) {
  SceneView v = base_scene();
  SceneVehicle sv = vehicle_at(4.5, 4.5, kRed);
  sv.front = 1;
  v.vehicles.push_back(sv);
  Renderer r(400, 400);
  const FrameLayout l = r.layout(v);
  const int row = l.centre_py(4);
  const int east = static_cast<int>(l.px(4.5 + 0.25)), west = static_cast<int>(l.px(4.5 - 0.25));
  Image a = r.draw(v);
  EXPECT_NE(a.at(east, row), kRed);
  EXPECT_EQ(a.at(west, row), kRed);
  v.vehicles[0].front = -1;
  Image b = r.draw(v);
  EXPECT_EQ(b.at(east, row), kRed);
  EXPECT_NE(b.at(west, row), kRed);
}

TEST(Renderer, AViolatingVehicleHasARedOutline) {
  SceneView v = base_scene();
  v.vehicles.push_back(vehicle_at(4.5, 4.5, kBlue));
  Renderer r(400, 400);
  const FrameLayout l = r.layout(v);
  // Just outside the body's long side (half-width 0.25 cells): the dark outline, then the red one.
  const int col = l.centre_px(4), row = static_cast<int>(l.py(4.5 + 0.25 + 0.08));
  EXPECT_NE(r.draw(v).at(col, row), kViolating);
  v.vehicles[0].violating = true;
  const Image& img = r.draw(v);
  EXPECT_EQ(img.at(col, row), kViolating);
  EXPECT_EQ(img.at(col, l.centre_py(4)), kBlue);  // the body keeps its colour
}

}  // namespace
}  // namespace hw
