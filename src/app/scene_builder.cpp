#include "src/app/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/renderer.hpp"

namespace hw {
namespace {

Rgba hsv(double h, double s, double v) {
  const double c = v * s, hp = std::fmod(h, 1.0) * 6.0, x = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1) r = c, g = x;
  else if (hp < 2) r = x, g = c;
  else if (hp < 3) g = c, b = x;
  else if (hp < 4) g = x, b = c;
  else if (hp < 5) r = x, b = c;
  else r = c, b = x;
  const double m = v - c;
  auto q = [&](double u) { return static_cast<std::uint8_t>(std::lround(255 * (u + m))); };
  return {q(r), q(g), q(b), 255};
}

/// +1 if the vehicle's next (else last) move along its trajectory goes to +x/+y, -1 if to -x/-y.
int front_of(const VehicleRuntime& r) {
  const auto& st = r.traj.steps;
  auto sign = [](Decision d) { return (d == Decision::E || d == Decision::N) ? 1 : -1; };
  for (std::size_t k = r.k; k < st.size(); ++k)
    if (is_move(st[k].d)) return sign(st[k].d);
  for (std::size_t k = std::min(r.k, st.size()); k-- > 0;)
    if (is_move(st[k].d)) return sign(st[k].d);
  return 1;
}

}  // namespace

Rgba vehicle_color(int v) {
  // Golden-angle hues, no greens, so vehicles never look like reserved cells.
  // The golden-angle sequence is squeezed onto the hues outside [0.17, 0.47) (yellow-green to cyan).
  const double h = std::fmod(0.47 + 0.70 * std::fmod(0.03 + v * 0.6180339887498949, 1.0), 1.0);
  const double s = (v % 3 == 0) ? 0.85 : (v % 3 == 1 ? 0.65 : 0.95);
  const double val = (v % 2 == 0) ? 0.95 : 0.78;
  return hsv(h, s, val);
}

SceneView build_scene(const Simulator& sim) {
  const Grid& g = sim.grid();
  const WorldState& w = sim.world();
  const Scenario& sc = sim.scenario();
  SceneView view;
  view.width = g.width();
  view.height = g.height();
  view.wrap = g.wrap();
  if (g.has_obstacles()) {
    view.blocked.resize(g.cells());
    for (int c = 0; c < g.cells(); ++c) view.blocked[c] = g.blocked(g.cell(c)) ? 1 : 0;
  }
  view.reserved.assign(g.cells(), 0);
  const int n = static_cast<int>(w.states.size());
  for (int v = 0; v < n; ++v)
    for (int c : sim.hub().reserved(v)) view.reserved[c] = 1;

  view.paths.reserve(n);
  view.vehicles.reserve(n);
  for (int v = 0; v < n; ++v) {
    const VehicleState& s = w.states[v];
    const VehicleRuntime& r = w.vehicles[v];
    const Rgba col = vehicle_color(v);
    // Remaining trajectory: the vehicle's position, then the cell centres of the steps after the current one.
    if (r.mode != Mode::Idle && !r.traj.trivial() && r.k < r.traj.steps.size()) {
      ScenePolyline pl;
      pl.color = kTrajectory;
      pl.points.push_back({s.x, s.y});
      // While driving a leg, k stays at the leg's first step: skip the leg cells already behind the vehicle.
      std::size_t start = r.k;
      if (r.mode == Mode::Moving) {
        const int here = g.index(g.cell_at(s.x, s.y));
        for (std::size_t m = 0; m < r.leg.size(); ++m)
          if (r.leg[m] == here) {
            start = std::min(r.k + m, r.traj.steps.size() - 1);
            break;
          }
      }
      Cell prev = r.traj.steps[start].s.cell;
      for (std::size_t k = start + 1; k < r.traj.steps.size(); ++k) {
        const Cell c = r.traj.steps[k].s.cell;
        if (c == prev) continue;
        const ScenePoint& p = pl.points.back();
        const double cx = c.i + 0.5, cy = c.j + 0.5;
        pl.points.push_back({p.x + g.delta(p.x, cx), p.y + g.delta(p.y, cy)});  // unwrapped: no jump at a seam
        prev = c;
      }
      if (pl.points.size() >= 2) view.paths.push_back(std::move(pl));
    }
    if (r.has_target) view.targets.push_back({r.target.i, r.target.j, col});
    SceneVehicle sv;
    sv.x = s.x;
    sv.y = s.y;
    sv.theta = s.theta;
    sv.length = sc.footprint.length;
    sv.width = sc.footprint.width;
    sv.front = front_of(r);
    sv.color = col;
    sv.violating = sim.monitor().violating(v);
    view.vehicles.push_back(sv);
  }

  const RunSummary sum = sim.summary();
  char line[256];
  std::snprintf(line, sizeof line, "t = %.2f s   planner %s   dynamics %s   %dx%d %s", w.time, sc.planner.name.c_str(),
                sc.dynamics.c_str(), g.width(), g.height(), g.wrap() ? "torus" : "grid");
  view.overlay.emplace_back(line);
  std::snprintf(line, sizeof line, "%d vehicles   avg speed %.3f cells/s   %ld missions", n, sum.avg_speed,
                sum.missions_completed);
  view.overlay.emplace_back(line);
  std::string bad;  // vehicles drawn with a red outline (they broke I2 or I3 at this step)
  for (int v = 0; v < n; ++v)
    if (view.vehicles[v].violating) bad += (bad.empty() ? "" : " ") + std::to_string(v);
  if (!bad.empty()) view.overlay.push_back("red outline: I2/I3 violated by vehicle(s) " + bad);
  return view;
}

}  // namespace hw
