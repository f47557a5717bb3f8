#include "src/core/distance_table.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "src/core/trajectory.hpp"

namespace hw {
namespace {

/// Cache budget: total table entries kept before the cache is emptied (4 bytes each: 128 MB).
constexpr std::size_t kMaxCachedEntries = std::size_t{1} << 25;

}  // namespace

DistanceTable::DistanceTable(const Grid& grid) : grid_(grid) {}

const std::vector<std::int32_t>& DistanceTable::to(Cell goal) {
  const int g = grid_.index(goal);
  if (g == last_goal_ && last_) return *last_;
  auto it = tables_.find(g);
  if (it == tables_.end()) {
    if (cached_entries_ + grid_.cells() > kMaxCachedEntries) {
      tables_.clear();
      cached_entries_ = 0;
    }
    std::vector<std::int32_t> dist(grid_.cells(), kUnreachable);
    ++builds_;
    if (!grid_.blocked(goal)) {
      queue_.assign(1, g);
      dist[g] = 0;
      for (std::size_t head = 0; head < queue_.size(); ++head) {
        const int c = queue_[head];
        const Cell cc = grid_.cell(c);
        for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
          Cell n;
          if (!grid_.neighbor(cc, d, n)) continue;  // moves are reversible: distances to g = distances from g
          const int k = grid_.index(n);
          if (dist[k] != kUnreachable) continue;
          dist[k] = dist[c] + 1;
          queue_.push_back(k);
        }
      }
    }
    cached_entries_ += dist.size();
    it = tables_.emplace(g, std::move(dist)).first;
  }
  last_goal_ = g;
  last_ = &it->second;
  return it->second;
}

DistanceTable& distance_table_for(const Grid& grid) {
  thread_local std::unique_ptr<DistanceTable> table;
  if (!table || table->grid().id() != grid.id()) table = std::make_unique<DistanceTable>(grid);
  return *table;
}

double map_distance(const Grid& grid, Cell from, Cell goal) {
  const std::int32_t d = distance_table_for(grid).distance(from, goal);
  return d == DistanceTable::kUnreachable ? std::numeric_limits<double>::infinity() : static_cast<double>(d);
}

double exact_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal) {
  const std::int32_t d = distance_table_for(grid).distance(s.cell, goal);
  if (d == DistanceTable::kUnreachable) return std::numeric_limits<double>::infinity();
  const int dx = std::abs(grid.idelta(s.cell.i, goal.i));
  const int dy = std::abs(grid.idelta(s.cell.j, goal.j));
  // Any route with both x and y offsets turns at least once; so does one that must leave its current axis.
  const bool turn = (dx != 0 && dy != 0) || (dx != 0 && s.r == Orient::V) || (dy != 0 && s.r == Orient::H);
  return d / lim.v_max + (turn ? turn_time(lim) : 0.0);
}

}  // namespace hw
