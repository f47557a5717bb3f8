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
double SafetyMonitor::margin(const Reserved& reserved, int v, double x, double y, double theta, bool inside) const {
  // The footprint's bounds [x0, x1] x [y0, y1] (the box I2 tests) against every cell within one cell of them that
  // v does not hold: the gap to a cell apart from the box, or minus the depth of a cell the box overlaps.
  double hx, hy;
  footprint_half_extents(fp_, theta, hx, hy);
  const double x0 = x - hx, x1 = x + hx, y0 = y - hy, y1 = y + hy;
  if (inside) {
    // Only a margin below the smallest so far matters. The box lies in v's cells (I2's test passed); if the box
    // grown by that smallest margin r still overlaps the same cells, every point within r of the box is in them
    // and this margin is at least r (to within kFootprintSlack): nothing to compute (most checks).
    const double r = std::max(min_margin_, 0.0);
    constexpr double e = kFootprintSlack;
    if (floor_int(x0 - r + e) == floor_int(x0 + e) && floor_int(x1 + r - e) == floor_int(x1 - e) &&
        floor_int(y0 - r + e) == floor_int(y0 + e) && floor_int(y1 + r - e) == floor_int(y1 - e)) {
      return kMarginCap;
    }
  }
  const int i0 = floor_int(x0) - 1, i1 = floor_int(x1) + 1, j0 = floor_int(y0) - 1, j1 = floor_int(y1) + 1;
  double m = kMarginCap;
  for (int j = j0; j <= j1; ++j) {
    const double gy = std::max(j - y1, y0 - (j + 1));  // > 0: apart along y; <= 0: minus the overlap
    for (int i = i0; i <= i1; ++i) {
      const int c = box_cell_index(*grid_, i, j);
      if (c >= 0) {
        // The cell -> vehicle map is exact unless an I1 conflict overwrote it: then ask the list.
        const bool mine = overlaps_ == 0 ? (seen_step_[c] == step_ && seen_[c] == v) : [&] {
          const auto l = reserved(v);
          return std::find(l.begin(), l.end(), c) != l.end();
        }();
        if (mine) continue;
      }
      const double gx = std::max(i - x1, x0 - (i + 1));
      const double d = (gx > 0.0 || gy > 0.0) ? std::sqrt(std::max(gx, 0.0) * std::max(gx, 0.0) +
                                                          std::max(gy, 0.0) * std::max(gy, 0.0))
                                              : std::max(gx, gy);
      m = std::min(m, d);
    }
  }
  // I2's test lets the box touch an unreserved cell by kFootprintSlack: the margin is then 0, not negative.
  return inside ? std::max(m, 0.0) : std::min(m, -kFootprintSlack);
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
    const bool in2 = box_inside(v, s.x, s.y, s.theta);
    if (margin_on_) min_margin_ = std::min(min_margin_, margin(reserved, v, s.x, s.y, s.theta, in2));
    if (!in2) {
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
      const bool in3 = box_inside(v, sx, sy, s.theta);
      if (margin_on_) min_margin_ = std::min(min_margin_, margin(reserved, v, sx, sy, s.theta, in3));
      if (!in3) {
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
