#pragma once
/// \file The emergent-highway map: per cell, how far vehicles travelled in each of the four directions over a
/// time window, the dominant direction and its strength (net flow = dominant minus opposite).
#include <array>
#include <string>
#include <vector>

#include "render/scene_view.hpp"
#include "src/sim/simulator.hpp"

namespace hw {

/// Colour of a cell whose dominant direction is d in the highway map (E orange, W blue, N purple, S teal).
Rgba highway_color(Dir d);

/// Accumulates directional travel per cell; sample() once per physics step.
class HighwayMap {
 public:
  /// A map for grids of width x height cells.
  HighwayMap(int width, int height);
  /// Adds |v| * dt (cells) of each moving vehicle to its cell's bin for its direction of travel; dt in s.
  void sample(const Simulator& sim, double dt);
  /// Forgets everything sampled (start of a new window).
  void clear();
  /// Simulated time sampled since the last clear(), s.
  double seconds() const { return seconds_; }
  /// Distance travelled in cell c (dense index) in direction d, cells.
  double flow(int c, Dir d) const { return flow_[static_cast<std::size_t>(c) * 4 + static_cast<int>(d)]; }
  /// Direction with the most travel in cell c (ties: N, S, E, W order).
  Dir dominant(int c) const;
  /// Net flow of cell c: travel in the dominant direction minus travel in the opposite one, cells.
  double net(int c) const;
  /// Sum over cells of net flow / sum of travel along each cell's dominant axis: 1 = every cell one-way, 0 = balanced.
  double one_wayness() const;
  /// The map as a scene: cells shaded by dominant direction (depth = net / largest net), arrows where strong,
  /// `header` lines then a legend line as overlay.
  SceneView view(bool wrap, std::vector<std::string> header) const;

 private:
  int width_;
  int height_;
  std::vector<double> flow_;
  double seconds_ = 0.0;
};

}  // namespace hw
