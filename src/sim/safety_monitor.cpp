#include "src/sim/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "src/core/bang_bang.hpp"
#include "src/sim/worker_pool.hpp"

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
  return check_impl([&hub](int v) { return hub.reserved(v); }, [&hub](int v) { return hub.list_version(v); },
                    hub.version(), states, time, counts);
}

std::string SafetyMonitor::check_lists(const std::vector<std::vector<int>>& lists, std::uint64_t version,
                                       const std::vector<VehicleState>& states, double time, SafetyCounts& counts) {
  return check_impl([&lists](int v) { return std::span<const int>(lists[v]); }, nullptr, version, states, time,
                    counts);
}

std::string SafetyMonitor::check_lists(const std::vector<std::vector<int>>& lists, std::uint64_t version,
                                       const std::vector<std::uint64_t>& list_versions,
                                       const std::vector<VehicleState>& states, double time, SafetyCounts& counts) {
  return check_impl([&lists](int v) { return std::span<const int>(lists[v]); },
                    [&list_versions](int v) { return list_versions[v]; }, version, states, time, counts);
}

bool SafetyMonitor::owned(int v, int i, int j) const {
  const int c = box_cell_index(*grid_, i, j);
  return c >= 0 && seen_step_[c] == step_ && seen_[c] == v;
}

// The footprint's range b (at heading theta), all of whose cells v's list holds (by the map), extended cell by cell
// along the axis of travel while the next column (row) of the range is held too; at most one lap of a torus long.
SafetyMonitor::Run SafetyMonitor::make_run(int v, const CellBox& b, double theta) const {
  Run r;
  for (int j = b.j0; j <= b.j1; ++j)
    for (int i = b.i0; i <= b.i1; ++i)
      if (!owned(v, i, j)) return r;  // the map disagrees (an I1 conflict overwrote it): no run
  r.i0 = b.i0;
  r.i1 = b.i1;
  r.j0 = b.j0;
  r.j1 = b.j1;
  const bool along_x = orient_of(theta) == Orient::H;
  const int lap = along_x ? grid_->width() : grid_->height();
  auto column = [&](int i) {
    for (int j = r.j0; j <= r.j1; ++j)
      if (!owned(v, i, j)) return false;
    return true;
  };
  auto row = [&](int j) {
    for (int i = r.i0; i <= r.i1; ++i)
      if (!owned(v, i, j)) return false;
    return true;
  };
  if (along_x) {
    while (r.i1 - r.i0 + 1 < lap && column(r.i1 + 1)) ++r.i1;
    while (r.i1 - r.i0 + 1 < lap && column(r.i0 - 1)) --r.i0;
  } else {
    while (r.j1 - r.j0 + 1 < lap && row(r.j1 + 1)) ++r.j1;
    while (r.j1 - r.j0 + 1 < lap && row(r.j0 - 1)) --r.j0;
  }
  r.x0 = r.i0;
  r.x1 = r.i1 + 1.0;
  r.y0 = r.j0;
  r.y1 = r.j1 + 1.0;
  r.theta = theta;
  footprint_half_extents(fp_, theta, r.hx, r.hy);
  return r;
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

// The exact path: every cell of the footprint's range against the cell -> vehicle map built from the lists; on a
// miss (or an I1 conflict that overwrote the map) the exact list-based check.
template <class Reserved>
bool SafetyMonitor::box_inside(const Reserved& reserved, int v, double x, double y, double theta,
                               std::vector<int>& scratch) const {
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
  footprint_cells(*grid_, fp_, x, y, theta, scratch);
  const auto mine = reserved(v);
  for (int c : scratch)
    if (c < 0 || std::find(mine.begin(), mine.end(), c) == mine.end()) return false;
  return true;
}

template <class Reserved>
long SafetyMonitor::check_range(const Reserved& reserved, const std::vector<VehicleState>& states, bool rebuilt,
                                int begin, int end, std::vector<int>& scratch, long& bad) {
  long walks = 0;
  long failed = 0;  // a local count: `bad` could alias the byte stores below and be reloaded every vehicle
  for (int v = begin; v < end; ++v) {
    const VehicleState& s = states[v];
    const bool list_changed = rebuilt && list_step_[v] == changes_;
    Run& run = runs_[v];
    if (list_changed || !fast_) run = Run{};
    // A vehicle at rest at the same pose, with an unchanged list, gives the same answer as last step.
    const VehicleState& l = last_[v];
    if (fast_ && !list_changed && last_ok_[v] == 3 && s.v == 0.0 && s.omega == 0.0 && s.x == l.x && s.y == l.y &&
        s.theta == l.theta) {
      continue;
    }
    last_[v] = s;
    std::uint8_t ok = 0;
    const bool along_x = orient_of(s.theta) == Orient::H;
    const double stop = std::copysign(braking_distance(s.v, Axis1D{lim_.v_max, lim_.u_max}), s.v);  // signed, cells
    const double sx = s.x + (along_x ? stop : 0.0), sy = s.y + (along_x ? 0.0 : stop);
    if (s.theta == run.theta) {
      // The fast path: the pose and the stop pose against the run, four comparisons each.
      if (run.contains_at(s.x, s.y)) ok |= 1;
      if (stop == 0.0 || run.contains_at(sx, sy)) ok |= 2;
    } else if (run.i0 <= run.i1) {
      // A new heading (turning): the footprint's range against the run.
      if (run.contains(footprint_box(fp_, s.x, s.y, s.theta))) ok |= 1;
      if (stop == 0.0 || run.contains(footprint_box(fp_, sx, sy, s.theta))) ok |= 2;
    }
    // I2: footprint inside own reserved cells.
    if (!(ok & 1) && (++walks, box_inside(reserved, v, s.x, s.y, s.theta, scratch))) {
      ok |= 1;
      if (fast_) run = make_run(v, footprint_box(fp_, s.x, s.y, s.theta), s.theta);
    }
    // I3: the full-braking stop pose is inside own reserved cells.
    if (stop == 0.0) {
      ok |= 2;
    } else if (!(ok & 2) && (++walks, box_inside(reserved, v, sx, sy, s.theta, scratch))) {
      ok |= 2;
    }
    if (margin_on_) {  // serial only (see set_margin)
      min_margin_ = std::min(min_margin_, margin(reserved, v, s.x, s.y, s.theta, ok & 1));
      if (stop != 0.0) min_margin_ = std::min(min_margin_, margin(reserved, v, sx, sy, s.theta, ok & 2));
    }
    last_ok_[v] = ok;
    if (ok != 3) ++failed;
  }
  bad = failed;
  return walks;
}

template <class Reserved, class ListVersion>
void SafetyMonitor::rebuild_map(const Reserved& reserved, [[maybe_unused]] const ListVersion& list_version, int n,
                                double time) {
  ++step_;
  overlaps_ = 0;
  overlap_text_.clear();
  for (int v = 0; v < n; ++v) {
    const auto mine = reserved(v);
    store_list(v, mine);
    if constexpr (!std::is_null_pointer_v<ListVersion>) list_version_[v] = list_version(v);
    for (int c : mine) {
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
  map_exact_ = !std::is_null_pointer_v<ListVersion> && overlaps_ == 0;
}

template <class Reserved, class ListVersion>
bool SafetyMonitor::update_map(const Reserved& reserved, const ListVersion& list_version, int n) {
  // The map is exact: every cell of lists_[v] maps to v. Take out the old cells of every changed list first (a
  // cell handed from one vehicle to another in this round is then no conflict), then put in the new ones.
  changed_.clear();
  for (int v = 0; v < n; ++v) {
    if (list_version(v) == list_version_[v]) continue;
    changed_.push_back(v);
    for (int c : lists_[v])
      if (seen_step_[c] == step_ && seen_[c] == v) seen_step_[c] = -1;
  }
  for (int v : changed_) {
    const auto mine = reserved(v);
    for (int c : mine) {
      if (seen_step_[c] == step_ && seen_[c] != v) return false;  // I1: the rebuild counts and describes it
      seen_step_[c] = step_;
      seen_[c] = v;
    }
    list_version_[v] = list_version(v);
    store_list(v, mine);
  }
  return true;
}

template <class List>
void SafetyMonitor::store_list(int v, const List& mine) {
  if (std::equal(mine.begin(), mine.end(), lists_[v].begin(), lists_[v].end())) return;
  lists_[v].assign(mine.begin(), mine.end());
  list_step_[v] = changes_;
}

template <class Reserved, class ListVersion>
void SafetyMonitor::begin_impl(const Reserved& reserved, [[maybe_unused]] const ListVersion& list_version,
                               std::uint64_t version, int n, double time) {
  const auto size = static_cast<std::size_t>(n);
  if (last_.size() != size) {
    last_.assign(size, VehicleState{-1e300, -1e300, 0, 0, 0});
    last_ok_.assign(size, 0);
    lists_.assign(size, {});
    list_step_.assign(size, -1);
    list_version_.assign(size, 0);
    runs_.assign(size, Run{});
    hub_version_ = ~0ull;
    map_exact_ = false;
  }
  // I1: reserved sets disjoint. The lists change only when the hub's version does: update the cell -> vehicle
  // map then, note which vehicles' lists changed, and count the conflicts found at every step they persist. With
  // per-vehicle list versions (the hub's) and an exact map, only the lists whose version moved are read; the full
  // rebuild runs otherwise (the first check, lists without versions, while a conflict persists, a new conflict).
  rebuilt_ = version != hub_version_;
  bad_ = 0;
  if (rebuilt_) {
    hub_version_ = version;
    ++changes_;
    bool updated = false;
    if constexpr (!std::is_null_pointer_v<ListVersion>) updated = map_exact_ && update_map(reserved, list_version, n);
    if (!updated) rebuild_map(reserved, list_version, n, time);
  }
}

template <class Reserved>
std::string SafetyMonitor::end_impl(const Reserved& reserved, const std::vector<VehicleState>& states, double time,
                                    SafetyCounts& counts) {
  std::string first;
  auto note = [&](const std::string& s) {
    if (first.empty()) first = s;
  };
  const int n = static_cast<int>(states.size());
  counts.reservation_overlaps += overlaps_;
  if (overlaps_ > 0) note(overlap_text_);
  // Counted and described in vehicle order; skipped when every vehicle passed (most steps).
  for (int v = 0; v < n && bad_ > 0; ++v) {
    if (last_ok_[v] == 3) continue;
    const VehicleState& s = states[v];
    if (!(last_ok_[v] & 1)) {
      footprint_cells(*grid_, fp_, s.x, s.y, s.theta, cells_);
      ++counts.footprint_outside;
      std::ostringstream os;
      os << "I2 violated at t=" << time << " s: vehicle " << v << " at (" << s.x << ", " << s.y
         << ") covers cells " << cells_text(*grid_, cells_) << " but holds "
         << cells_text(*grid_, {reserved(v).begin(), reserved(v).end()});
      note(os.str());
    }
    if (!(last_ok_[v] & 2)) {
      const double stop = std::copysign(braking_distance(s.v, Axis1D{lim_.v_max, lim_.u_max}), s.v);
      const bool along_x = orient_of(s.theta) == Orient::H;
      footprint_cells(*grid_, fp_, s.x + (along_x ? stop : 0.0), s.y + (along_x ? 0.0 : stop), s.theta, cells_);
      ++counts.cannot_stop;
      std::ostringstream os;
      os << "I3 violated at t=" << time << " s: vehicle " << v << " at (" << s.x << ", " << s.y << ") speed " << s.v
         << " would stop over cells " << cells_text(*grid_, cells_) << " but holds "
         << cells_text(*grid_, {reserved(v).begin(), reserved(v).end()});
      note(os.str());
    }
  }
  return first;
}

template <class Reserved, class ListVersion>
std::string SafetyMonitor::check_impl(const Reserved& reserved, const ListVersion& list_version,
                                      std::uint64_t version, const std::vector<VehicleState>& states, double time,
                                      SafetyCounts& counts) {
  const int n = static_cast<int>(states.size());
  begin_impl(reserved, list_version, version, n, time);
  // I2 and I3 per vehicle (in vehicle ranges on the pool's threads), then counted and described in vehicle order.
  if (pool_ != nullptr && pool_->parts() > 1 && !margin_on_) {
    scratch_.resize(static_cast<std::size_t>(pool_->parts()));
    part_walks_.assign(static_cast<std::size_t>(pool_->parts()), 0);
    part_bad_.assign(static_cast<std::size_t>(pool_->parts()), 0);
    pool_->run(
        n,
        [&](int begin, int end, int part) {
          part_walks_[part] = check_range(reserved, states, rebuilt_, begin, end, scratch_[part], part_bad_[part]);
        },
        min_per_thread_);
    for (long w : part_walks_) walks_ += w;
    for (long b : part_bad_) bad_ += b;
  } else {
    long bad = 0;
    walks_ += check_range(reserved, states, rebuilt_, 0, n, cells_, bad);
    bad_ += bad;
  }
  return end_impl(reserved, states, time, counts);
}

void SafetyMonitor::begin_check(const Hub& hub, int vehicles, double time) {
  begin_impl([&hub](int v) { return hub.reserved(v); }, [&hub](int v) { return hub.list_version(v); },
             hub.version(), vehicles, time);
}

void SafetyMonitor::check_vehicles(const Hub& hub, const std::vector<VehicleState>& states, int begin, int end) {
  long failed = 0;
  walks_ += check_range([&hub](int v) { return hub.reserved(v); }, states, rebuilt_, begin, end, cells_, failed);
  bad_ += failed;
}

std::string SafetyMonitor::end_check(const Hub& hub, const std::vector<VehicleState>& states, double time,
                                     SafetyCounts& counts) {
  return end_impl([&hub](int v) { return hub.reserved(v); }, states, time, counts);
}

}  // namespace hw
