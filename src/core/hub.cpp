#include "src/core/hub.hpp"

#include <algorithm>
#include <utility>

namespace hw {

Hub::Hub(const Grid& grid, int vehicles)
    : grid_(&grid),
      owner_(grid.cells(), -1),
      reserved_(vehicles),
      list_version_(vehicles, 0),
      trajectories_(vehicles),
      index_(grid, vehicles),
      occupant_(grid.cells(), -1),
      occupant_cells_(vehicles, -1),
      congestion_(grid.cells(), 0.0),
      silent_since_(vehicles, std::numeric_limits<double>::infinity()) {}

int Hub::request(int v, std::span<const int> path) {
  int held = 0;
  for (int c : path) {
    if (owner_[c] == v) {
      ++held;
      continue;
    }
    if (owner_[c] != -1) break;
    owner_[c] = v;
    reserved_[v].push_back(c);
    ++held;
    ++version_;
    ++list_version_[v];
  }
  return held;
}

void Hub::release_except(int v, std::span<const int> keep) {
  auto& mine = reserved_[v];
  auto it = std::remove_if(mine.begin(), mine.end(), [&](int c) {
    if (std::find(keep.begin(), keep.end(), c) != keep.end()) return false;
    owner_[c] = -1;
    ++version_;
    return true;
  });
  if (it != mine.end()) ++list_version_[v];
  mine.erase(it, mine.end());
}

void Hub::publish(int v, Trajectory tr) {
  index_.publish(*grid_, v, tr);
  trajectories_[v] = std::move(tr);
}

void Hub::set_occupants(std::span<const int> cell_of_vehicle) {
  for (int c : occupant_cells_)
    if (c >= 0) occupant_[c] = -1;
  for (std::size_t v = 0; v < cell_of_vehicle.size(); ++v) {
    occupant_cells_[v] = cell_of_vehicle[v];
    if (cell_of_vehicle[v] >= 0) occupant_[cell_of_vehicle[v]] = static_cast<int>(v);
  }
}

}  // namespace hw
