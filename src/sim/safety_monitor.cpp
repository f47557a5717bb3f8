#include "src/sim/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/core/bang_bang.hpp"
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
  return check_impl([&hub](int v) { return hub.reserved(v); }, hub.version(), states, time, counts);
}

std::string SafetyMonitor::check_lists(const std::vector<std::vector<int>>& lists, std::uint64_t version,
                                       const std::vector<VehicleState>& states, double time, SafetyCounts& counts) {
  return check_impl([&lists](int v) { return std::span<const int>(lists[v]); }, version, states, time, counts);
}

template <class Reserved>
std::string SafetyMonitor::check_impl(const Reserved& reserved, std::uint64_t version,
                                      const std::vector<VehicleState>& states, double time, SafetyCounts& counts) {
  std::string first;
  auto note = [&](const std::string& s) {
    if (first.empty()) first = s;
  };
  const int n = static_cast<int>(states.size());
  // I1: reserved sets disjoint. The lists change only when the hub's version does: rebuild the cell -> vehicle
  // map then, and count the conflicts found at every step they persist.
  const bool rebuilt = version != hub_version_;
  if (rebuilt) {
    hub_version_ = version;
    ++step_;
    overlaps_ = 0;
    overlap_text_.clear();
    for (int v = 0; v < n; ++v) {
      for (int c : reserved(v)) {
        if (seen_step_[c] == step_ && seen_[c] != v) {
          ++overlaps_;
          if (overlap_text_.empty()) {
            std::ostringstream os;
            os << "I1 violated at t=" << time << " s: cell " << cells_text(*grid_, {c}) << " reserved by vehicles "
               << seen_[c] << " and " << v;
            overlap_text_ = os.str();
          }
        }
        seen_step_[c] = step_;
        seen_[c] = v;
      }
    }
  }
  counts.reservation_overlaps += overlaps_;
  if (overlaps_ > 0) note(overlap_text_);
  if (last_.size() != states.size()) {
    last_.assign(states.size(), VehicleState{-1e300, -1e300, 0, 0, 0});
    last_ok_.assign(states.size(), 0);
  }
  auto inside = [&](int v, const std::vector<int>& cells) {
    const auto mine = reserved(v);
    for (int c : cells)
      if (c < 0 || std::find(mine.begin(), mine.end(), c) == mine.end()) return false;
    return true;
  };
  // Fast check against the cell -> vehicle map built from the reservation lists above; on a miss (or an I1
  // conflict that overwrote the map) fall back to the exact list-based check.
  auto box_inside = [&](int v, double x, double y, double theta) {
    const CellBox b = footprint_box(fp_, x, y, theta);
    bool fast = true;
    for (int j = b.j0; j <= b.j1 && fast; ++j) {
      for (int i = b.i0; i <= b.i1; ++i) {
        const int c = box_cell_index(*grid_, i, j);
        if (c < 0 || seen_step_[c] != step_ || seen_[c] != v) {
          fast = false;
          break;
        }
      }
    }
    if (fast) return true;
    footprint_cells(*grid_, fp_, x, y, theta, cells_);
    return inside(v, cells_);
  };
  for (int v = 0; v < n; ++v) {
    const VehicleState& s = states[v];
    // A vehicle at rest at the same pose, with unchanged reservations, gives the same answer as last step.
    const VehicleState& l = last_[v];
    if (!rebuilt && last_ok_[v] == 3 && s.v == 0.0 && s.omega == 0.0 && s.x == l.x && s.y == l.y &&
        s.theta == l.theta) {
      continue;
    }
    last_[v] = s;
    last_ok_[v] = 3;
    // I2: footprint inside own reserved cells.
    if (!box_inside(v, s.x, s.y, s.theta)) {
      last_ok_[v] &= ~1;
      footprint_cells(*grid_, fp_, s.x, s.y, s.theta, cells_);
      ++counts.footprint_outside;
      std::ostringstream os;
      os << "I2 violated at t=" << time << " s: vehicle " << v << " at (" << s.x << ", " << s.y
         << ") covers cells " << cells_text(*grid_, cells_) << " but holds " << cells_text(*grid_, {reserved(v).begin(), reserved(v).end()});
      note(os.str());
    }
    // I3: the full-braking stop pose is inside own reserved cells.
    const double stop = std::copysign(braking_distance(s.v, Axis1D{lim_.v_max, lim_.u_max}), s.v);  // signed, cells
    if (stop != 0.0) {
      const bool along_x = orient_of(s.theta) == Orient::H;
      const double sx = s.x + (along_x ? stop : 0.0), sy = s.y + (along_x ? 0.0 : stop);
      if (!box_inside(v, sx, sy, s.theta)) {
        last_ok_[v] &= ~2;
        footprint_cells(*grid_, fp_, sx, sy, s.theta, cells_);
        ++counts.cannot_stop;
        std::ostringstream os;
        os << "I3 violated at t=" << time << " s: vehicle " << v << " at (" << s.x << ", " << s.y << ") speed " << s.v
           << " would stop over cells " << cells_text(*grid_, cells_) << " but holds "
           << cells_text(*grid_, {reserved(v).begin(), reserved(v).end()});
        note(os.str());
      }
    }
  }
  return first;
}

}  // namespace hw
