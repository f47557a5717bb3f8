#pragma once
/// \file One A* engine for both the plain search over sigma = (cell, R) and the time-augmented search over
/// (sigma, motion, time bucket). States have dense ids and live in a small hash table reused between searches
/// (planning/state_table.hpp), so the hot loop allocates nothing per node (the heap and the table only grow past
/// their largest earlier size).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "planning/open_heap.hpp"
#include "planning/state_table.hpp"
#include "src/core/discrete.hpp"
#include "src/core/grid.hpp"
#include "src/core/limits.hpp"
#include "src/core/trajectory.hpp"

namespace hw {

/// How one search is set up.
struct SearchSpec {
  DiscreteState start;       ///< start state (at rest)
  Cell goal;                 ///< target cell (any orientation)
  bool timed = false;        ///< time-augmented: states (sigma, motion, time), timing-model costs, Wait decisions
  double wait_step = 1.0;    ///< timed: length of one Wait and width of one time bucket, s
  double horizon = 20.0;     ///< timed: waits allowed and times told apart only up to this time after the start, s
  long max_expansions = -1;  ///< search bound in expanded nodes (-1: unbounded)
};

/// What a search found: the decisions (Wait entries carry their durations in `waits`).
struct SearchResult {
  std::vector<Decision> decisions;  ///< decisions from the start, without the final stop
  std::vector<double> waits;        ///< durations of the Wait decisions, in order, s
  long expanded = 0;                ///< nodes expanded
  double cost = 0.0;                ///< cost of the path found (time + penalties), s
  bool found = false;               ///< a path to the goal was found within the bound
};

/// One candidate step handed to a cost policy (times relative to the start of the search). Read as a layer
/// (sigma_k, t_k, d_k) of the trajectory, the vehicle stays in `from` from t_from to t_next taking decision d there.
struct StepQuery {
  int from = 0;                    ///< cell (dense index) the step starts in
  int to = 0;                      ///< cell (dense index) the step ends in (== from for Rot and Wait)
  Decision d = Decision::Wait;     ///< the decision
  double t0 = 0.0;                 ///< moves: time the centre of `to` is reached; Rot/Wait: start (after braking), s
  double t1 = 0.0;                 ///< moves: estimated time of leaving `to`; Rot/Wait: end, s
  Decision d_in = Decision::Wait;  ///< decision that brought the vehicle into `from` (Wait at the start)
  double t_from = 0.0;             ///< time the centre of `from` was reached (start of the stay in `from`), s
  double t_next = 0.0;             ///< time the next state is reached (end of the stay in `from`), s
};

/// Time of the acceleration (or deceleration) overhead of a leg beyond cruise, s: v-bar / (2 u-bar).
inline double accel_overhead(const Limits& lim) { return lim.unit_time ? 0.0 : 0.5 * lim.v_max / lim.u_max; }

/// Admissible heuristic of the paper: torus Manhattan distance / v-bar, plus one turn if the route needs one, s.
double grid_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal);

/// Reusable A* search. A cost policy `P` supplies, per candidate step:
///   bool admit(int from, int to, Decision d) const;   // false prunes the step (one-way lanes)
///   double penalty(const StepQuery& q) const;         // extra cost >= 0, s (the engine relies on >= 0: it skips
///                                                     // pricing a step that cannot improve on a state)
/// and optionally
///   double final_stay(int cell, Decision d_in, double t) const;  // extra cost of resting in the goal from t, s
class SearchEngine {
 public:
  /// Runs one search; the result's vectors are reused (pass the same object every time).
  template <class P>
  void search(const Grid& grid, const Limits& lim, const SearchSpec& spec, const P& policy, SearchResult& out);

 private:
  void prepare_grid(const Grid& grid);
  void prepare_goal(const Grid& grid, Cell goal);
  double heuristic(int cell, int r, int m) const;
  void prepare_heuristic();  // h_turn_, h_accel_ from t_turn_ and acc_
  static int heuristic_case(bool dx, bool dy, bool horiz, bool moving) {
    return static_cast<int>(dx) | static_cast<int>(dy) << 1 | static_cast<int>(horiz) << 2 | static_cast<int>(moving) << 3;
  }

  StateTable table_;  // the states reached by the current search
  OpenHeap heap_;  // the open list (exact-tie order of std::push_heap / std::pop_heap on (f, g))
  std::vector<int> path_;
  // Per-grid tables (rebuilt when a grid with another id() is searched).
  std::uint64_t grid_id_ = 0;
  bool grid_ready_ = false;
  std::vector<Cell> coord_;  // dense index -> cell (no division in the heuristic)
  std::vector<int> nbr_;  // cell * 4 + Dir -> neighbouring cell (dense index), -1 when off the grid or blocked
  // Per-search tables of the goal: |dx| per column and |dy| per row (wrap-aware), cells; exact distances on maps
  // with obstacles (the shared per-thread table; nothing else queries that table during a search).
  std::vector<int> hx_, hy_;
  const std::int32_t* dist_ = nullptr;
  // Per-search constants.
  double t_move_ = 1.0, t_turn_ = 1.0, acc_ = 0.5;
  bool timed_ = false;
  // The heuristic's turn and acceleration terms by heuristic_case(), s (per search).
  double h_turn_[16] = {};
  double h_accel_[16] = {};
};

// ---------------------------------------------------------------------------------------------------------------

inline double SearchEngine::heuristic(int cell, int r, int m) const {
  const Cell c = coord_[cell];
  const int dx = hx_[c.i];
  const int dy = hy_[c.j];
  if (dx == 0 && dy == 0) return 0.0;  // at the goal (its final stop is already in g)
  // Maps with obstacles: exact (breadth-first) distance instead of Manhattan; +inf when unreachable.
  double cells_to_go = dx + dy;
  if (dist_) {
    const std::int32_t d = dist_[cell];
    cells_to_go = d < 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(d);  // < 0: unreachable
  }
  // The turn and the acceleration terms of this case (prepare_heuristic), added in the same order as written out:
  // (cells_to_go * t_move + turn) + accel.
  const int k = heuristic_case(dx != 0, dy != 0, r == static_cast<int>(Orient::H), m != 0);
  const double h = cells_to_go * t_move_ + h_turn_[k];
  return timed_ ? h + h_accel_[k] : h;
}

inline void SearchEngine::prepare_heuristic() {
  for (int k = 0; k < 16; ++k) {
    const bool mx = k & 1, my = k & 2, horiz = k & 4, moving = k & 8;
    const bool turn = (mx && my) || (mx && !horiz) || (my && horiz);
    h_turn_[k] = turn ? t_turn_ : 0.0;
    // Every leg pays an acceleration and a deceleration; a leg under way has paid its acceleration.
    const int legs = mx + my;
    const bool along = moving && ((horiz && mx) || (!horiz && my));
    h_accel_[k] = along ? acc_ + 2.0 * acc_ * (legs - 1) : (moving ? acc_ : 0.0) + 2.0 * acc_ * legs;
  }
}

template <class P>
void SearchEngine::search(const Grid& grid, const Limits& lim, const SearchSpec& spec, const P& policy,
                          SearchResult& out) {
  out.decisions.clear();
  out.waits.clear();
  out.expanded = 0;
  out.cost = 0.0;
  out.found = false;
  const int cells = grid.cells();
  timed_ = spec.timed;
  t_move_ = 1.0 / lim.v_max;
  t_turn_ = turn_time(lim);
  acc_ = timed_ ? accel_overhead(lim) : 0.0;
  prepare_heuristic();
  // A move's duration by the motion m of the state it leaves and the move k (0: E/N, motion 1; 1: W/S, motion 2):
  // continuing the leg, starting from rest, or reversing (timed search; the plain search: one cell at v-bar).
  double move_dt[3][2];
  for (int mm = 0; mm < 3; ++mm) {
    for (int k = 0; k < 2; ++k) {
      double dt = t_move_;
      if (timed_) dt += mm == k + 1 ? 0.0 : (mm == 0 ? acc_ : 2.0 * acc_);
      move_dt[mm][k] = dt;
    }
  }
  const int buckets = timed_ ? std::max(1, static_cast<int>(std::ceil(spec.horizon / spec.wait_step))) + 1 : 1;
  const int motions = timed_ ? 3 : 1;
  table_.clear();
  prepare_grid(grid);
  prepare_goal(grid, spec.goal);
  const int* const nbr = nbr_.data();
  const double inv_bucket = timed_ ? 1.0 / spec.wait_step : 0.0;
  // Dense id = ((bucket * motions + m) * cells + cell) * 2 + r.
  auto make_id = [&](int cell, int r, int m, int b) { return ((b * motions + m) * cells + cell) * 2 + r; };
  auto bucket_of = [&](double t) {
    if (!timed_) return 0;
    const int b = static_cast<int>(t * inv_bucket);
    return b < buckets - 1 ? b : buckets - 1;
  };
  heap_.clear();
  const int start_cell = grid.index(spec.start.cell);
  const int goal_cell = grid.index(spec.goal);
  const int s0 = make_id(start_cell, static_cast<int>(spec.start.r), 0, 0);
  bool fresh = false;
  SearchState& first = table_.find_or_add(s0, fresh);
  first = {0.0, 0.0f, -1, static_cast<std::uint8_t>(Decision::Wait), false, start_cell};
  heap_.push({heuristic(start_cell, static_cast<int>(spec.start.r), 0), 0.0, s0, table_.position(first)});
  int found = -1;
  long expanded = 0;

  // A step is looked up before its penalty is priced: the penalty is >= 0, so a closed state, or one already
  // reached at a cost no higher than the step's cost without the penalty (`g_lb`), is left as it is without
  // pricing (floating-point addition of a value >= 0 never decreases a sum). `open` returns null for those.
  auto open = [&](int nid, double g_lb, bool& is_new) -> SearchState* {
    SearchState& n = table_.find_or_add(nid, is_new);
    if (n.closed || (!is_new && g_lb >= n.g)) return nullptr;
    return &n;
  };
  auto relax = [&](SearchState& n, bool is_new, int nid, double g, double t, int parent, Decision d, int cell, int r,
                   int m) {
    if (!is_new && g >= n.g) return;
    n = {g, static_cast<float>(t), parent, static_cast<std::uint8_t>(d), false, cell};
    heap_.push({g + heuristic(cell, r, m), g, nid, table_.position(n)});
  };

  while (!heap_.empty()) {
    const OpenNode cur = heap_.pop();
    SearchState& cs = table_.at(cur.slot);  // valid until the first relax below (which may grow the table)
    if (cs.closed || cur.g > cs.g) continue;
    cs.closed = true;
    // Decode the dense id; the motion follows from the decision that reached the state (moves E/N: 1, W/S: 2).
    const int r = cur.id & 1;
    const int cell = cs.cell;
    const Decision d_in = static_cast<Decision>(cs.dec);
    // Motion of a state: 0 at rest, 1 moving in + direction (E or N), 2 moving in - direction (W or S).
    static constexpr int kMotionAfter[kNumDecisions] = {1, 2, 1, 2, 0, 0};  // N, S, E, W, Rot, Wait
    const int m = timed_ ? kMotionAfter[cs.dec] : 0;
    if (cell == goal_cell) {
      found = cur.id;
      break;
    }
    if (spec.max_expansions >= 0 && expanded >= spec.max_expansions) break;
    ++expanded;
    const double t = cs.t;
    const double stop = m != 0 ? acc_ : 0.0;  // deceleration owed before anything but continuing the leg
    const Orient orient = static_cast<Orient>(r);
    // Moves along the current axis.
    const Decision moves[2] = {orient == Orient::H ? Decision::E : Decision::N,
                               orient == Orient::H ? Decision::W : Decision::S};
    for (int k = 0; k < 2; ++k) {
      const Decision d = moves[k];
      const int to = nbr[cell * 4 + static_cast<int>(move_dir(d))];
      if (to < 0) continue;
      if (!policy.admit(cell, to, d)) continue;
      const int nm = k + 1;
      const double dt = move_dt[m][k];
      const double tn = t + dt;
      // Arriving at the goal includes the final deceleration to rest (timed search).
      const double stop_at_goal = to == goal_cell ? acc_ : 0.0;
      const int nid = make_id(to, r, timed_ ? nm : 0, bucket_of(tn));
      bool is_new = false;
      SearchState* const n = open(nid, cur.g + dt, is_new);
      if (!n) continue;
      double pen = policy.penalty(StepQuery{cell, to, d, tn, tn + t_move_, d_in, t, tn});
      if constexpr (requires { policy.final_stay(to, d, tn); }) {
        if (to == goal_cell) pen += policy.final_stay(to, d, tn);
      }
      relax(*n, is_new, nid, cur.g + dt + pen + stop_at_goal, tn + stop_at_goal, cur.id, d, to, r, timed_ ? nm : 0);
    }
    // Turn in place (never two turns in a row: that is a slow wait).
    if (d_in != Decision::Rot) {
      const double tn = t + stop + t_turn_;
      const int nr = 1 - r;
      const int nid = make_id(cell, nr, 0, bucket_of(tn));
      bool is_new = false;
      if (SearchState* const n = open(nid, cur.g + stop + t_turn_, is_new)) {
        const double pen = policy.penalty(StepQuery{cell, cell, Decision::Rot, t + stop, tn, d_in, t, tn});
        relax(*n, is_new, nid, cur.g + stop + t_turn_ + pen, tn, cur.id, Decision::Rot, cell, nr, 0);
      }
    }
    // Wait (timed search only, within the horizon).
    if (timed_ && t < spec.horizon) {
      const double tn = t + stop + spec.wait_step;
      const int nid = make_id(cell, r, 0, bucket_of(tn));
      bool is_new = false;
      if (SearchState* const n = open(nid, cur.g + stop + spec.wait_step, is_new)) {
        const double pen = policy.penalty(StepQuery{cell, cell, Decision::Wait, t + stop, tn, d_in, t, tn});
        relax(*n, is_new, nid, cur.g + stop + spec.wait_step + pen, tn, cur.id, Decision::Wait, cell, r, 0);
      }
    }
  }
  out.expanded = expanded;
  if (found < 0) return;
  out.found = true;
  out.cost = table_.find(found)->g;
  path_.clear();
  for (int id = found; table_.find(id)->parent >= 0; id = table_.find(id)->parent) path_.push_back(id);
  std::reverse(path_.begin(), path_.end());
  for (int id : path_) {
    const Decision d = static_cast<Decision>(table_.find(id)->dec);
    if (d == Decision::Wait) {
      // Merge consecutive waits into one.
      if (!out.decisions.empty() && out.decisions.back() == Decision::Wait) {
        out.waits.back() += spec.wait_step;
        continue;
      }
      out.waits.push_back(spec.wait_step);
    }
    out.decisions.push_back(d);
  }
}

}  // namespace hw
