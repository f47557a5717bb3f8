#include "src/sim/reservations.hpp"

#include <algorithm>
#include <cmath>

#include "src/core/bang_bang.hpp"
#include "src/core/footprint.hpp"
#include "src/sim/executive.hpp"
#include "src/sim/faults.hpp"

namespace hw {
namespace {

constexpr double kCellEps = 1e-9;  // a look-ahead this close to a whole number of cells counts as that number

/// Cell k of the leg of r (== r.leg[k], dense): a leg is straight, so it is the break point w stepped back n - k
/// cells. Keeps the once-per-round walk below off the leg's heap storage (a cache miss per vehicle on large fleets).
Cell leg_cell(const Grid& g, const VehicleRuntime& r, int n, int k) {
  const int back = n - k;
  switch (move_dir(r.leg_d)) {
    case Dir::E: return g.offset(r.w_cell, -back, 0);
    case Dir::W: return g.offset(r.w_cell, back, 0);
    case Dir::N: return g.offset(r.w_cell, 0, -back);
    default: return g.offset(r.w_cell, 0, back);
  }
}

}  // namespace

double reservation_lookahead(const Limits& lim, double hub_period) {
  return braking_distance(lim.v_max, Axis1D{lim.v_max, lim.u_max}) + kLookaheadRounds * hub_period * lim.v_max +
         kLookaheadMargin;
}

void Reservations::reserve(const SimModel& m, WorldState& w, int v) {
  VehicleRuntime& r = w.vehicles[v];
  const VehicleState& s = w.states[v];
  footprint_cells(m.grid, m.sc.footprint, s.x, s.y, s.theta, keep_);
  if (r.mode == Mode::Moving) {
    const int n = static_cast<int>(r.leg.size()) - 1;
    const double to_w = along_to_w(m, w, v);
    const double progress = n - to_w;  // cells travelled along the leg
    const int here = std::clamp(static_cast<int>(std::floor(progress + 0.5)), 0, n);
    const double gd = std::min(reservation_lookahead(m.sc.limits, m.sc.hub_period), std::max(to_w, 0.0));  // |q - g|
    const int g_cell = std::clamp(static_cast<int>(std::floor(progress + gd + 0.5)), 0, n);
    bool reply_lost = false;
    if (!w.hub.holds(v, m.grid.index(leg_cell(m.grid, r, n, g_cell)))) {
      const int want = std::min(n, here + static_cast<int>(std::ceil(gd - kCellEps)));
      if (want > here) {
        // The cells from leg_cell, not from r.leg's heap storage (first touched here: a cache miss per vehicle
        // and round on large fleets, most of them vehicles held up that ask again every round).
        ask_.clear();
        for (int k = here + 1; k <= want; ++k) ask_.push_back(m.grid.index(leg_cell(m.grid, r, n, k)));
        send_request(m, w, v, ask_);
        reply_lost = grant_reply_lost(m, w);  // the hub granted, but the vehicle never hears of it this round
      }
    }
    if (!reply_lost) {
      int aim = here;
      while (aim < n && w.hub.holds(v, m.grid.index(leg_cell(m.grid, r, n, aim + 1)))) ++aim;
      r.aim = std::max(aim, r.aim);
      r.aim_cell = leg_cell(m.grid, r, n, r.aim);
    }
    for (int k = here; k <= r.aim; ++k) keep_.push_back(m.grid.index(leg_cell(m.grid, r, n, k)));
  }
  if (release_lost(m, w)) return;  // the hub keeps the cells until the next round
  w.hub.release_except(v, keep_);
}

void Reservations::claim_after_turn(const SimModel& m, WorldState& w, int v) {
  const VehicleRuntime& r = w.vehicles[v];
  if (r.mode == Mode::Rotating && r.k + 2 < r.traj.steps.size() && is_move(r.traj.steps[r.k + 1].d)) {
    const int next = m.grid.index(r.traj.steps[r.k + 2].s.cell);
    w.hub.request(v, std::span<const int>(&next, 1));
  }
}

}  // namespace hw
