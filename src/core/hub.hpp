#pragma once
/// \file The central hub: a blackboard of cell reservations and published trajectories. It only stores,
/// grants and releases; vehicles talk to it in one fixed order (their index order).
#include <limits>
#include <span>
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/space_time_index.hpp"
#include "src/core/trajectory.hpp"

namespace hw {

/// Reservations, published trajectories and shared per-cell fields of the fleet.
class Hub {
 public:
  /// A hub for `vehicles` vehicles on `grid` (the grid must outlive the hub).
  Hub(const Grid& grid, int vehicles);

  /// The grid the hub manages.
  const Grid& grid() const { return *grid_; }
  /// Number of vehicles.
  int vehicles() const { return static_cast<int>(reserved_.size()); }

  /// Owner of a cell (dense index), or -1 when free.
  int owner(int cell) const { return owner_[cell]; }
  /// Cells (dense indices) reserved by vehicle v, in the order they were granted.
  std::span<const int> reserved(int v) const { return reserved_[v]; }
  /// True if v holds the cell.
  bool holds(int v, int cell) const { return owner_[cell] == v; }
  /// Grants v the cells of `path` in order, stopping at the first cell held by another vehicle;
  /// returns how many leading cells of `path` v now holds.
  int request(int v, std::span<const int> path);
  /// Releases every cell of v that `keep` does not name.
  void release_except(int v, std::span<const int> keep);
  /// Counter that changes whenever any reservation is granted or released (for caches of reservation state).
  std::uint64_t version() const { return version_; }
  /// Counter that changes whenever a cell is granted to or released by v (for caches of one vehicle's list: the
  /// safety monitor re-reads only the lists whose counter moved).
  std::uint64_t list_version(int v) const { return list_version_[v]; }

  /// Publishes v's trajectory (replacing the previous one) and updates the space-time index.
  void publish(int v, Trajectory tr);
  /// The trajectory v published last (empty if none).
  const Trajectory& trajectory(int v) const { return trajectories_[v]; }
  /// The space-time index of all published trajectories.
  const SpaceTimeIndex& index() const { return index_; }

  /// Vehicle whose centre is in the cell (as of the last hub round), or -1.
  int occupant(int cell) const { return occupant_[cell]; }
  /// Records which vehicle occupies which cell (sim writes this every hub round).
  void set_occupants(std::span<const int> cell_of_vehicle);

  /// Congestion level c of each cell (added to transition costs by planners that use it), s.
  std::span<const double> congestion() const { return congestion_; }
  /// Mutable congestion levels (the simulator integrates them).
  std::span<double> congestion_mut() { return congestion_; }

  /// Time since which vehicle v has sent nothing (a silent failure), s; +infinity while it talks to the hub. Planners
  /// take a final rest to last until now only for vehicles they still hear from.
  double silent_since(int v) const { return silent_since_[v]; }
  /// Records that vehicle v fell silent at time t, s (+infinity: it talks again).
  void set_silent_since(int v, double t) { silent_since_[v] = t; }

  /// Simulation time of the current hub round, s.
  double now() const { return now_; }
  /// Sets the time of the current hub round, s.
  void set_now(double t) { now_ = t; }

 private:
  const Grid* grid_;
  std::vector<int> owner_;
  std::vector<std::vector<int>> reserved_;
  std::vector<std::uint64_t> list_version_;
  std::vector<Trajectory> trajectories_;
  SpaceTimeIndex index_;
  std::vector<int> occupant_;
  std::vector<int> occupant_cells_;
  std::vector<double> congestion_;
  std::vector<double> silent_since_;
  double now_ = 0.0;
  std::uint64_t version_ = 0;
};

}  // namespace hw
