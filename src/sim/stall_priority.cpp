#include "src/sim/stall_priority.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "src/sim/stall_detector.hpp"

namespace hw {
namespace {

constexpr double kYieldMargin = 0.5;     // both stays are widened by this before the overlap test, s
constexpr double kYieldFinalHold = 2.0;  // a final rest counts as lasting this long from its start (or now), s

}  // namespace

bool can_plan_now(const WorldState& w, int v) {
  const VehicleRuntime& r = w.vehicles[v];
  if (!r.active || !r.has_target) return false;
  switch (r.mode) {
    case Mode::Idle:
    case Mode::Waiting:
      return true;
    case Mode::Moving:
      return w.states[v].v == 0.0;
    case Mode::Rotating:
      return false;
  }
  return false;
}

void StallPriority::update(const SimModel& m, WorldState& w, double after) {
  const int n = m.sc.vehicle_count;
  rank_.assign(n, -1);
  order_.clear();
  const double release = m.opt.priority_release;
  const double mission_after = m.opt.priority_mission_after;
  if (after > 0.0) {
    std::vector<std::pair<double, int>> old;
    for (int v = 0; v < n; ++v) {
      VehicleRuntime& r = w.vehicles[v];
      // Eligible priority_after past its last progress, or priority_mission_after into its mission; ordered by when
      // it became eligible (the last progress, or the mission's start moved by the difference of the two).
      const bool on_mission = mission_after > 0.0 && w.time - r.mission_since >= mission_after;
      const double since =
          on_mission ? std::min(r.last_progress, r.mission_since + (mission_after - after)) : r.last_progress;
      if (!(r.active && r.has_target && (w.time - r.last_progress >= after || on_mission))) {
        if (release > 0.0) r.driving_back = false;
        continue;
      }
      if (release > 0.0) {
        const VehicleState& s = w.states[v];
        const int d = distance_to_go(m.grid, m.grid.cell_at(s.x, s.y), r.target);
        if (!(r.release_wait_of == r.last_progress)) {  // a new wait: its local clock starts where the wait began
          r.release_wait_of = r.last_progress;
          r.release_best = d;
          r.release_since = r.last_progress;
        } else if (d < r.release_best) {
          r.release_best = d;
          r.release_since = w.time;
        }
        r.driving_back = w.time - r.release_since < release;
        if (r.driving_back) continue;  // driving back toward its target: not stuck, no priority
      }
      old.push_back({since, v});
    }
    std::sort(old.begin(), old.end());  // oldest first, then by index: deterministic
    for (const auto& [since, v] : old) {
      if (static_cast<int>(order_.size()) >= m.opt.priority_max) break;
      rank_[v] = static_cast<int>(order_.size());
      order_.push_back(v);
    }
  }
  for (int v = 0; v < n; ++v)
    if (rank_[v] < 0) w.vehicles[v].priority_planned = false;
}

bool StallPriority::driving_back(const WorldState& w, int v) const {
  return v >= 0 && v < static_cast<int>(w.vehicles.size()) && w.vehicles[v].driving_back;
}

int StallPriority::rank(int v) const { return v >= 0 && v < static_cast<int>(rank_.size()) ? rank_[v] : -1; }

std::span<const int> StallPriority::yield_to(int v) const {
  const int k = rank(v);
  return k < 0 ? std::span<const int>(order_) : std::span<const int>(order_.data(), static_cast<std::size_t>(k));
}

void StallPriority::record_paths(const SimModel& m, const WorldState& w) {
  paths_.resize(order_.size());
  for (std::size_t k = 0; k < order_.size(); ++k) {
    std::vector<int>& p = paths_[k];
    p.clear();
    const int u = order_[k];
    const VehicleState& s = w.states[u];
    p.push_back(m.grid.index(m.grid.cell_at(s.x, s.y)));
    const auto& st = w.hub.trajectory(u).steps;
    for (std::size_t i = 0; i < st.size(); ++i) {
      if (st[i].t > w.time + kYieldWindow) break;
      if (i + 1 < st.size() && st[i + 1].t < w.time) continue;  // already behind it
      const int c = m.grid.index(st[i].s.cell);
      if (std::find(p.begin(), p.end(), c) == p.end()) p.push_back(c);
    }
  }
}

std::span<const int> StallPriority::path(int u) const {
  const int k = rank(u);
  return k < 0 || k >= static_cast<int>(paths_.size()) ? std::span<const int>() : std::span<const int>(paths_[k]);
}

bool StallPriority::pushable(const WorldState& w, int q) const {
  if (q < 0 || q >= static_cast<int>(rank_.size()) || rank_[q] >= 0 || !can_plan_now(w, q) || pushing(w, q))
    return false;
  const VehicleState& s = w.states[q];
  const int c = w.hub.grid().index(w.hub.grid().cell_at(s.x, s.y));
  const int o = w.hub.owner(c);
  return w.hub.occupant(c) == q && (o < 0 || o == q);
}

void StallPriority::note_push(WorldState& w, int v) {
  w.vehicles[v].push_plans = w.vehicles[v].plans;
}

bool StallPriority::pushing(const WorldState& w, int v) const {
  if (v < 0 || v >= static_cast<int>(w.vehicles.size())) return false;
  const VehicleRuntime& r = w.vehicles[v];
  return r.push_plans >= 0 && r.plans == r.push_plans && r.mode != Mode::Idle;
}

namespace {

// Trajectory of vehicle v from where it stands (at rest) now along `route` (dense cells, each a neighbour of the
// one before, its own cell excluded), turning where it must, then waiting kRefugeWait s.
Trajectory route_trajectory(const SimModel& m, const WorldState& w, int v, std::span<const int> route) {
  const Grid& g = m.grid;
  const VehicleState& s = w.states[v];
  std::vector<Decision> decisions;
  std::vector<double> waits;
  Orient r = orient_of(s.theta);
  Cell here = g.cell_at(s.x, s.y);
  const Cell start = here;
  for (int c : route) {
    const Cell to = g.cell(c);
    Dir dir = Dir::N;
    for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
      Cell nb;
      if (g.neighbor(here, d, nb) && nb == to) dir = d;
    }
    const Decision mv = static_cast<Decision>(static_cast<int>(dir));
    if (!allowed(r, mv)) {
      decisions.push_back(Decision::Rot);
      r = toggled(r);
    }
    decisions.push_back(mv);
    here = to;
  }
  decisions.push_back(Decision::Wait);
  waits.push_back(kRefugeWait);
  return make_trajectory(g, {start, orient_of(s.theta)}, w.time, decisions, waits, m.sc.limits);
}

}  // namespace

bool StallPriority::plan_push(const SimModel& m, const WorldState& w, int x, int u, std::vector<Push>& out) const {
  out.clear();
  const Grid& g = m.grid;
  const std::span<const int> up = path(u);
  const auto at = [&](std::span<const int> p, int c) {
    const auto it = std::find(p.begin(), p.end(), c);
    return it == p.end() ? -1 : static_cast<int>(it - p.begin());
  };
  const VehicleState& s = w.states[x];
  const int c0 = g.index(g.cell_at(s.x, s.y));
  if (at(up, c0) <= 0) return false;  // not on u's path (or u's own cell)
  const std::span<const int> ys = yield_to(x);
  const auto on_any_path = [&](int c) {
    for (int y : ys)
      if (at(path(y), c) >= 0) return true;
    return false;
  };
  // On a floor with obstacles the vehicles on the route are pushed on along it (a chain); on an open grid (the
  // paper's torus) x alone drives the whole route, as before chains were added, so those runs stay as they were.
  const bool chain = g.has_obstacles();
  // Breadth-first over cells (N, S, E, W order: deterministic), at most kRefugeDepth deep. pusher[k]: the vehicle
  // standing in cells[k] that moves on along the route (-1: a free cell).
  std::vector<int> cells{c0}, parent{-1}, depth{0}, pusher{x};
  int found = -1;
  for (std::size_t k = 0; k < cells.size() && found < 0; ++k) {
    if (depth[k] >= kRefugeDepth) continue;
    const int c = cells[k];
    for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
      Cell nb;
      if (!g.neighbor(g.cell(c), d, nb)) continue;
      const int n = g.index(nb);
      if (std::find(cells.begin(), cells.end(), n) != cells.end()) continue;
      const int j = at(up, n);
      if (j >= 0 && at(up, c) != j - 1) continue;  // onto u's path only one step further along it
      const int o = w.hub.owner(n), q = w.hub.occupant(n);
      const bool free = (o < 0 || o == x) && (q < 0 || q == x);
      if (chain) {
        if (!free && !(q >= 0 && pushable(w, q))) continue;  // held by a vehicle that cannot be pushed on now
        if (static_cast<int>(cells.size()) >= kPushSearchCells) break;
      } else if (!free && (j < 0 || o == u || q == u || rank_[o >= 0 ? o : q] >= 0)) {
        continue;  // open grid: a held cell is passable only further along u's path (its vehicle is pushed on ahead)
      }
      cells.push_back(n);
      parent.push_back(static_cast<int>(k));
      depth.push_back(depth[k] + 1);
      pusher.push_back(free ? -1 : q);
      if (free && !on_any_path(n)) {
        found = static_cast<int>(cells.size()) - 1;
        break;
      }
    }
  }
  if (found < 0) return false;
  std::vector<int> route;  // node indices from c0 (inclusive) to the refuge
  for (int k = found; k >= 0; k = parent[k]) route.push_back(k);
  std::reverse(route.begin(), route.end());
  // Each vehicle on the route drives to the cell of the next one on it; the last one to the refuge. Front first.
  std::size_t end = route.size() - 1;  // position of the cell the current vehicle drives to
  for (std::size_t i = route.size() - 1; i-- > 0;) {
    const int v = pusher[route[i]];
    if (v < 0 || (!chain && v != x)) continue;
    std::vector<int> leg;
    for (std::size_t j = i + 1; j <= end; ++j) leg.push_back(cells[route[j]]);
    out.push_back({v, route_trajectory(m, w, v, leg)});
    end = i;
  }
  return true;
}

void StallPriority::find_yielders(const SimModel& m, const WorldState& w, std::vector<Yielder>& out) const {
  out.clear();
  const double now = w.time;
  const double t_move = 1.0 / m.sc.limits.v_max;
  for (int u : order_) {
    const int ru = rank_[u];
    const auto& st = w.hub.trajectory(u).steps;
    for (std::size_t k = 0; k < st.size(); ++k) {
      if (st[k].t > now + kYieldWindow) break;
      const double lo = (k == 0 ? std::min(now, st[k].t) : st[k].t - t_move) - kYieldMargin;
      const double hi = (k + 1 < st.size() ? st[k + 1].t : std::max(st[k].t, now) + kYieldFinalHold) + kYieldMargin;
      if (hi < now) continue;
      for (const StayInterval& s : w.hub.index().stays(m.grid.index(st[k].s.cell))) {
        const int x = s.vehicle;
        if (x == u || (rank_[x] >= 0 && rank_[x] <= ru)) continue;  // itself, or a vehicle it yields to
        double a_in = s.t_in - t_move, a_out = s.t_out;
        if (std::isinf(a_out)) {
          const double from = std::max(static_cast<double>(s.t_in), now);
          a_in = from - t_move;
          a_out = from + kYieldFinalHold;
        }
        if (a_out < lo || a_in > hi || a_out < now) continue;
        if (std::none_of(out.begin(), out.end(), [x](const Yielder& y) { return y.vehicle == x; })) out.push_back({x, u});
      }
    }
    // The vehicle standing in the next cell of its path, even if its published stays do not meet it (it plans to
    // leave before u comes, but may be waiting for a cell that is not freed, as in a cycle of four in a 2x2 square).
    const std::span<const int> p = path(u);
    const int x = p.size() > 1 && m.grid.has_obstacles() ? w.hub.occupant(p[1]) : -1;  // (open grids: as before)
    if (x >= 0 && x != u && !(rank_[x] >= 0 && rank_[x] <= ru) && can_plan_now(w, x)) {
      if (std::none_of(out.begin(), out.end(), [x](const Yielder& y) { return y.vehicle == x; })) out.push_back({x, u});
    }
  }
}

}  // namespace hw
