#include "planning/whca_planner.hpp"

#include <algorithm>
#include <cmath>

#include "planning/plan_builder.hpp"
#include "planning/yield_constraint.hpp"

namespace hw {
namespace {

/// Cost of a step that breaks a hard constraint: larger than any real path, so such a step is taken only when
/// nothing else is left inside the search bound.
constexpr double kBlocked = 1e6;

struct Constraints {
  const Hub& hub;
  const WhcaParams& p;
  const Limits& lim;
  int self;
  double now;
  std::span<const int> yield_to = {};  // stall priority: vehicles whose stays are hard constraints above all others
  bool priority = false;               // stall priority: the others (not in yield_to) are ignored
  int start = -1;                      // start cell (dense), for the yield test's grace
  const PassageMap* passages = nullptr;  // passage rule (passage_rule), null when off
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery& q) const {
    double c = congestion_cost(hub, q.to, q.d);
    if (!yield_to.empty() && yield_conflict(hub, yield_to, lim, YieldTest{p.window, p.margin, p.final_hold, start}, self, now, q))
      c += kYieldBlocked;
    if (priority) return c;
    if (passages && passage_conflict(hub, *passages, lim, p.passage_rule, p.window, self, now, q)) c += kPassageBlocked;
    bool hit = whca_conflict(hub, p, lim, self, now, q);
    if (!hit && is_move(q.d)) {
      // The cell being left stays occupied until the centre of the next one is reached (from rest: plus the
      // acceleration): a move may start only once nobody else needs that cell any more.
      StepQuery back = q;
      back.to = q.from;
      back.d = Decision::Wait;
      back.t0 = q.t0 - 1.0 / lim.v_max - accel_overhead(lim);
      back.t1 = q.t0;
      hit = back.t0 >= 0.0 && whca_conflict(hub, p, lim, self, now, back);
    }
    return c + (hit ? kBlocked : 0.0);
  }
};

struct Free {
  bool admit(int, int, Decision) const { return true; }
  double penalty(const StepQuery&) const { return 0.0; }
};

}  // namespace

bool whca_conflict(const Hub& hub, const WhcaParams& p, const Limits& lim, int self, double now, const StepQuery& q) {
  if (q.t0 > p.window) return false;  // beyond the window other vehicles are ignored
  const double t_move = 1.0 / lim.v_max;
  // A move occupies `to` from about one cell-time before its centre is reached; a turn or wait from its start.
  const double lo = now + (is_move(q.d) ? q.t0 - t_move : q.t0) - p.margin;
  const double hi = now + q.t1 + p.margin;
  if (q.t0 <= p.reserved_hold) {
    const int o = hub.owner(q.to);
    if (o >= 0 && o != self) return true;
  }
  for (const StayInterval& s : hub.index().stays(q.to)) {
    if (s.vehicle == self) continue;
    double a_in = s.t_in - t_move, a_out = s.t_out;
    if (std::isinf(a_out)) {  // final rest: it plans its next leg as soon as it arrives (and is heard from)
      a_in = std::max(static_cast<double>(s.t_in), std::min(now, hub.silent_since(s.vehicle))) - t_move;
      a_out = a_in + t_move + p.final_hold;
    }
    if (a_out >= lo && a_in <= hi) return true;
  }
  return false;
}

std::size_t whca_cut(const Trajectory& tr, double now, double period) {
  const auto& st = tr.steps;
  for (std::size_t k = 1; k + 1 < st.size(); ++k) {
    if (st[k].t < now + period - 1e-9) continue;
    const bool at_rest = !is_move(st[k].d) || !is_move(st[k - 1].d) || st[k - 1].d != st[k].d;
    if (at_rest) return k;
  }
  return st.empty() ? 0 : st.size() - 1;
}

PlanResult WhcaPlanner::plan(const PlanRequest& req, const Hub& hub) {
  const Grid& grid = hub.grid();
  SearchSpec spec;
  spec.start = req.start;
  spec.goal = req.goal;
  spec.timed = true;
  spec.wait_step = p_.wait_step;
  spec.horizon = p_.window;
  spec.max_expansions = p_.max_expansions;
  fell_back_ = false;
  Constraints cons{hub, p_, req.limits, req.vehicle, req.now, req.yield_to, req.priority, grid.index(req.start.cell)};
  if (p_.passage_rule > 0.0 && !req.priority) cons.passages = &passages_.get(grid);
  engine_.search(grid, req.limits, spec, cons, result_);
  long expanded = 0;  // nodes of a windowed search that was given up
  if (result_.found && result_.cost >= kBlocked) {
    // Boxed in within the window (e.g. by paths planned before it through its own cell): keep the path with the
    // fewest conflicts, then the fastest; reservations keep it safe.
    ++boxed_;
    fell_back_ = true;
  }
  if (!result_.found) {
    // Search bound exhausted: take the plain shortest path (reservations keep it safe).
    ++fallbacks_;
    fell_back_ = true;
    expanded = result_.expanded;
    SearchSpec plain;
    plain.start = req.start;
    plain.goal = req.goal;
    plain.max_expansions = p_.max_expansions;
    engine_.search(grid, req.limits, plain, Free{}, result_);
  }
  PlanResult r = to_plan_result(grid, req, result_);
  r.expanded += expanded;
  if (!r.found) return r;
  // Re-plan period: stop at the first break point after it (the vehicle is at rest there anyway).
  const std::size_t keep =
      p_.period > 0.0 ? whca_cut(r.trajectory, req.now, p_.period) : result_.decisions.size();
  if (keep < result_.decisions.size()) {
    std::size_t waits = 0;
    for (std::size_t k = 0; k < keep; ++k) waits += result_.decisions[k] == Decision::Wait;
    result_.decisions.resize(keep);
    result_.waits.resize(waits);
    r.trajectory = make_trajectory(grid, req.start, req.now, result_.decisions, result_.waits, req.limits);
  }
  return r;
}

}  // namespace hw
