#include "planning/yield_constraint.hpp"

#include <algorithm>
#include <cmath>

namespace hw {
namespace {

bool listed(std::span<const int> vs, int v) { return std::find(vs.begin(), vs.end(), v) != vs.end(); }

// Does a vehicle of ys stay in `cell` during [t0, t1] (relative to now; a move in from t0 - one cell-time)?
bool meets(const Hub& hub, std::span<const int> ys, const Limits& lim, const YieldTest& test, int self, double now,
           int cell, bool move, double t0, double t1) {
  const double t_move = 1.0 / lim.v_max;
  const double lo = now + (move ? t0 - t_move : t0) - test.margin;
  const double hi = now + t1 + test.margin;
  if (t0 <= 1.0) {  // the cell is reserved by one of them right now
    const int o = hub.owner(cell);
    if (o >= 0 && o != self && listed(ys, o)) return true;
  }
  for (const StayInterval& s : hub.index().stays(cell)) {
    if (s.vehicle == self || !listed(ys, s.vehicle)) continue;
    double a_in = s.t_in - t_move, a_out = s.t_out;
    if (std::isinf(a_out)) {  // final rest: from its arrival (or now, if later) for final_hold
      a_in = std::max(static_cast<double>(s.t_in), std::min(now, hub.silent_since(s.vehicle))) - t_move;
      a_out = a_in + t_move + test.final_hold;
    }
    if (a_out >= lo && a_in <= hi) return true;
  }
  return false;
}

}  // namespace

bool yield_conflict(const Hub& hub, std::span<const int> ys, const Limits& lim, const YieldTest& test, int self,
                    double now, const StepQuery& q) {
  if (ys.empty() || q.t0 > test.window) return false;
  const bool grace_to = q.to == test.start && q.t0 < kYieldGrace;  // waiting where it stands: unavoidable at first
  if (!grace_to && meets(hub, ys, lim, test, self, now, q.to, is_move(q.d), q.t0, q.t1)) return true;
  if (!is_move(q.d)) return false;
  // The cell being left stays occupied until the centre of the next one is reached (from rest: plus the
  // acceleration).
  const double back0 = q.t0 - 1.0 / lim.v_max - accel_overhead(lim);
  if (q.from == test.start && back0 < kYieldGrace) return false;  // leaving its start cell at once
  return back0 >= 0.0 && meets(hub, ys, lim, test, self, now, q.from, false, std::max(0.0, back0), q.t0);
}

}  // namespace hw
