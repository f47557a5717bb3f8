#include "planning/astar_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hw {

double grid_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal) {
  const int dx = std::abs(grid.idelta(s.cell.i, goal.i));
  const int dy = std::abs(grid.idelta(s.cell.j, goal.j));
  const bool turn = (dx != 0 && dy != 0) || (dx != 0 && s.r == Orient::V) || (dy != 0 && s.r == Orient::H);
  return (dx + dy) / lim.v_max + (turn ? turn_time(lim) : 0.0);
}

long GridAStar::search(const Grid& grid, const Limits& lim, DiscreteState start, Cell goal,
                       std::vector<Decision>& out, Penalty penalty, const void* ctx, long max_expansions) {
  const int n = grid.cells() * 2;
  if (static_cast<int>(g_.size()) != n) {
    g_.assign(n, 0.0);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    closed_.assign(n, 0);
    gen_ = 0;
  }
  if (++gen_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    gen_ = 1;
  }
  const double t_move = 1.0 / lim.v_max;
  const double t_turn = turn_time(lim);
  auto id_of = [&](DiscreteState s) { return grid.index(s.cell) * 2 + static_cast<int>(s.r); };
  auto state_of = [&](int id) { return DiscreteState{grid.cell(id / 2), static_cast<Orient>(id % 2)}; };
  auto cmp = [](const Node& a, const Node& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); };
  heap_.clear();
  const int s0 = id_of(start);
  stamp_[s0] = gen_;
  g_[s0] = 0.0;
  parent_[s0] = -1;
  closed_[s0] = 0;
  heap_.push_back({grid_heuristic(grid, lim, start, goal), 0.0, s0});
  long expanded = 0;
  int found = -1;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const Node cur = heap_.back();
    heap_.pop_back();
    if (closed_[cur.id] || cur.g > g_[cur.id]) continue;
    closed_[cur.id] = 1;
    const DiscreteState s = state_of(cur.id);
    if (s.cell == goal) {
      found = cur.id;
      break;
    }
    if (max_expansions >= 0 && expanded >= max_expansions) break;
    ++expanded;
    for (Decision d : {Decision::N, Decision::S, Decision::E, Decision::W, Decision::Rot}) {
      const auto next = transition(grid, s, d);
      if (!next) continue;
      const int nid = id_of(*next);
      double cost = cur.g + (d == Decision::Rot ? t_turn : t_move);
      if (penalty) cost += penalty(ctx, grid.index(s.cell), grid.index(next->cell), d);
      if (stamp_[nid] != gen_) {
        stamp_[nid] = gen_;
        closed_[nid] = 0;
        g_[nid] = std::numeric_limits<double>::infinity();
      }
      if (closed_[nid] || cost >= g_[nid]) continue;
      g_[nid] = cost;
      parent_[nid] = cur.id;
      heap_.push_back({cost + grid_heuristic(grid, lim, *next, goal), cost, nid});
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    }
  }
  out.clear();
  if (found < 0) return -1;
  // Walk back and recover the decisions.
  for (int id = found; parent_[id] >= 0; id = parent_[id]) {
    const DiscreteState a = state_of(parent_[id]);
    const DiscreteState b = state_of(id);
    if (a.r != b.r) {
      out.push_back(Decision::Rot);
      continue;
    }
    for (Decision d : {Decision::N, Decision::S, Decision::E, Decision::W}) {
      const auto t = transition(grid, a, d);
      if (t && *t == b) {
        out.push_back(d);
        break;
      }
    }
  }
  std::reverse(out.begin(), out.end());
  return expanded;
}

PlanResult AStarPlanner::plan(const PlanRequest& req, const Hub& hub) {
  PlanResult r;
  const long e = search_.search(hub.grid(), req.limits, req.start, req.goal, decisions_);
  if (e < 0) return r;
  r.found = true;
  r.expanded = e;
  r.trajectory = make_trajectory(hub.grid(), req.start, req.now, decisions_, {}, req.limits);
  return r;
}

}  // namespace hw
