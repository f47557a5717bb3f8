#include "src/app/highway_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/renderer.hpp"

namespace hw {
namespace {

Rgba mix(Rgba a, Rgba b, double t) {
  auto m = [t](std::uint8_t x, std::uint8_t y) { return static_cast<std::uint8_t>(std::lround(x + (y - x) * t)); };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), 255};
}

}  // namespace

Rgba highway_color(Dir d) {
  switch (d) {
    case Dir::E: return {235, 120, 25, 255};
    case Dir::W: return {35, 100, 225, 255};
    case Dir::N: return {165, 55, 200, 255};
    case Dir::S: return {15, 165, 150, 255};
  }
  return {0, 0, 0, 255};
}

HighwayMap::HighwayMap(int width, int height)
    : width_(width), height_(height), flow_(static_cast<std::size_t>(width) * height * 4, 0.0) {}

void HighwayMap::sample(const Simulator& sim, double dt) {
  const Grid& g = sim.grid();
  for (const VehicleState& s : sim.world().states) {
    if (std::fabs(s.v) < 1e-9) continue;
    const bool horizontal = orient_of(s.theta) == Orient::H;
    const Dir d = horizontal ? (s.v > 0 ? Dir::E : Dir::W) : (s.v > 0 ? Dir::N : Dir::S);
    flow_[static_cast<std::size_t>(g.index(g.cell_at(s.x, s.y))) * 4 + static_cast<int>(d)] += std::fabs(s.v) * dt;
  }
  seconds_ += dt;
}

void HighwayMap::clear() {
  std::fill(flow_.begin(), flow_.end(), 0.0);
  seconds_ = 0.0;
}

Dir HighwayMap::dominant(int c) const {
  Dir best = Dir::N;
  for (Dir d : {Dir::S, Dir::E, Dir::W})
    if (flow(c, d) > flow(c, best)) best = d;
  return best;
}

double HighwayMap::net(int c) const {
  const Dir d = dominant(c);
  return flow(c, d) - flow(c, opposite(d));
}

double HighwayMap::one_wayness() const {
  double num = 0, den = 0;
  for (int c = 0; c < width_ * height_; ++c) {
    const Dir d = dominant(c);
    num += flow(c, d) - flow(c, opposite(d));
    den += flow(c, d) + flow(c, opposite(d));
  }
  return den > 0 ? num / den : 0.0;
}

SceneView HighwayMap::view(bool wrap, std::vector<std::string> header) const {
  SceneView v;
  v.width = width_;
  v.height = height_;
  v.wrap = wrap;
  double max_net = 0;
  for (int c = 0; c < width_ * height_; ++c) max_net = std::max(max_net, net(c));
  for (int c = 0; c < width_ * height_ && max_net > 0; ++c) {
    const double s = net(c) / max_net;
    if (s < 0.02) continue;
    const Dir d = dominant(c);
    const int i = c % width_, j = c / width_;
    v.fills.push_back({i, j, mix(kBackground, highway_color(d), 0.15 + 0.85 * s)});
    if (s < 0.1) continue;
    const Cell st = dir_step(d);
    const double cx = i + 0.5, cy = j + 0.5;
    ScenePolyline pl;
    pl.points = {{cx - 0.3 * st.i, cy - 0.3 * st.j}, {cx + 0.2 * st.i, cy + 0.2 * st.j}};
    pl.color = mix(highway_color(d), Rgba{0, 0, 0, 255}, 0.55);
    pl.width = 0.05 + 0.1 * s;
    v.paths.push_back(std::move(pl));
  }
  v.overlay = std::move(header);
  char line[256];
  std::snprintf(line, sizeof line, "E orange  W blue  N purple  S teal   depth = net flow / max (%.3f veh/s)   one-wayness %.2f",
                seconds_ > 0 ? max_net / seconds_ : 0.0, one_wayness());
  v.overlay.emplace_back(line);
  return v;
}

}  // namespace hw
