#include "src/sim/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/core/footprint.hpp"

namespace hw {
namespace {

std::string cells_text(const Grid& g, const std::vector<int>& cells) {
  std::ostringstream os;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k) os << " ";
    if (cells[k] < 0) {
      os << "[off-grid]";
      continue;
    }
    const Cell c = g.cell(cells[k]);
    os << "[" << c.i << "," << c.j << "]";
  }
  return os.str();
}

}  // namespace

SafetyMonitor::SafetyMonitor(const Grid& grid, const Footprint& fp, const Limits& lim, int)
    : grid_(&grid), fp_(fp), lim_(lim), seen_(grid.cells(), -1), seen_step_(grid.cells(), -1) {}

std::string SafetyMonitor::check(const Hub& hub, const std::vector<VehicleState>& states, double time,
                                 SafetyCounts& counts) {
  ++step_;
  std::string first;
  auto note = [&](const std::string& s) {
    if (first.empty()) first = s;
  };
  const int n = static_cast<int>(states.size());
  // I1: reserved sets disjoint.
  for (int v = 0; v < n; ++v) {
    for (int c : hub.reserved(v)) {
      if (seen_step_[c] == step_ && seen_[c] != v) {
        ++counts.reservation_overlaps;
        std::ostringstream os;
        os << "I1 violated at t=" << time << " s: cell " << cells_text(*grid_, {c}) << " reserved by vehicles "
           << seen_[c] << " and " << v;
        note(os.str());
      }
      seen_step_[c] = step_;
      seen_[c] = v;
    }
  }
  auto inside = [&](int v, const std::vector<int>& cells) {
    const auto mine = hub.reserved(v);
    for (int c : cells)
      if (c < 0 || std::find(mine.begin(), mine.end(), c) == mine.end()) return false;
    return true;
  };
  for (int v = 0; v < n; ++v) {
    const VehicleState& s = states[v];
    // I2: footprint inside own reserved cells.
    footprint_cells(*grid_, fp_, s.x, s.y, s.theta, cells_);
    if (!inside(v, cells_)) {
      ++counts.footprint_outside;
      std::ostringstream os;
      os << "I2 violated at t=" << time << " s: vehicle " << v << " at (" << s.x << ", " << s.y
         << ") covers cells " << cells_text(*grid_, cells_) << " but holds " << cells_text(*grid_, {hub.reserved(v).begin(), hub.reserved(v).end()});
      note(os.str());
    }
    // I3: the full-braking stop pose is inside own reserved cells.
    const double stop = s.v * std::abs(s.v) / (2.0 * lim_.u_max);
    if (stop != 0.0) {
      const bool along_x = orient_of(s.theta) == Orient::H;
      footprint_cells(*grid_, fp_, s.x + (along_x ? stop : 0.0), s.y + (along_x ? 0.0 : stop), s.theta, cells_);
      if (!inside(v, cells_)) {
        ++counts.cannot_stop;
        std::ostringstream os;
        os << "I3 violated at t=" << time << " s: vehicle " << v << " at (" << s.x << ", " << s.y << ") speed " << s.v
           << " would stop over cells " << cells_text(*grid_, cells_) << " but holds "
           << cells_text(*grid_, {hub.reserved(v).begin(), hub.reserved(v).end()});
        note(os.str());
      }
    }
  }
  return first;
}

}  // namespace hw
