#include "physics/ideal_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "src/core/bang_bang_step.hpp"

namespace hw {

IdealDynamics::IdealDynamics(const DynamicsDef& def) : def_(def) {}

void IdealDynamics::reset(std::span<const VehicleState>) {}

namespace {

/// Unit-time mode (limits.accel: inf): constant speed v-bar, or pi/2 rad/s when turning, no acceleration phases.
void unit_time_advance(const Grid& grid, const Limits& lim, const MotionGoal& goal, double dt, VehicleState& s) {
  if (goal.kind == MotionGoal::Kind::Translate) {
    const bool along_x = goal.axis == Orient::H;
    const double pos = along_x ? s.x : s.y;
    const double e = goal.sign * grid.ahead(pos, along_x ? goal.x : goal.y, goal.sign);  // signed, cells
    const double step = lim.v_max * dt;
    if (std::abs(e) <= step + 1e-12) {
      if (along_x) s.x = goal.x; else s.y = goal.y;
      s.v = 0.0;
    } else {
      const double moved = e > 0 ? step : -step;
      if (along_x) s.x = grid.wrap_coord(s.x + moved); else s.y = grid.wrap_coord(s.y + moved);
      s.v = e > 0 ? lim.v_max : -lim.v_max;
    }
    s.omega = 0.0;
    return;
  }
  const double rate = 0.5 * std::numbers::pi;  // rad/s: a 90-degree turn in 1 s
  const double e = goal.theta - s.theta;
  if (std::abs(e) <= rate * dt + 1e-12) {
    s.theta = goal.theta;
    s.omega = 0.0;
  } else {
    s.theta += e > 0 ? rate * dt : -rate * dt;
    s.omega = e > 0 ? rate : -rate;
  }
  s.v = 0.0;
}

/// Fault (no brakes): if the step just integrated (from speed v0 to p.v, `moved` cells) decelerated harder than
/// brake_fraction * u-bar, replaces it by a step at that deceleration (to rest at most). Returns true if it did.
bool limit_braking(double v0, double brake_fraction, const Limits& lim, double dt, Phase1D& p, double& moved) {
  if (brake_fraction >= 1.0 || v0 == 0.0) return false;
  const double dv = p.v - v0;
  const double cap = brake_fraction * lim.u_max * dt;  // largest speed change the weak brakes allow, cells/s
  if ((dv > 0.0) == (v0 > 0.0) || std::abs(dv) <= cap) return false;  // not braking, or braking gently enough
  const double sign = v0 > 0.0 ? 1.0 : -1.0;
  double dx = 0.0;
  if (cap >= std::abs(v0)) {  // comes to rest within the step
    dx = 0.5 * v0 * (brake_fraction > 0.0 ? std::abs(v0) / (brake_fraction * lim.u_max) : dt);
    p.v = 0.0;
  } else {
    dx = v0 * dt - sign * 0.5 * cap * dt;
    p.v = v0 - sign * cap;
  }
  p.e += moved - dx;
  moved = dx;
  return true;
}

/// Fault (stuck throttle): full acceleration toward `sign` along the goal's axis up to v-bar (at v-bar at once in
/// unit-time mode); on a bounded grid the vehicle stops against the edge (its centre at the edge cell's centre).
void throttle_advance(const Grid& grid, const Limits& lim, const MotionGoal& goal, double dt, VehicleState& s) {
  const double vt = goal.sign * lim.v_max;
  double moved = 0.0;
  if (lim.unit_time) {
    moved = vt * dt;
    s.v = vt;
  } else {
    const double t1 = std::min(dt, std::abs(vt - s.v) / lim.u_max);  // time to reach v-bar, s
    const double u = vt > s.v ? lim.u_max : -lim.u_max;
    moved = s.v * t1 + 0.5 * u * t1 * t1 + vt * (dt - t1);
    s.v = t1 < dt ? vt : s.v + u * t1;
  }
  double& c = goal.axis == Orient::H ? s.x : s.y;
  c = grid.wrap_coord(c + moved);
  if (!grid.wrap()) {
    const double hi = (goal.axis == Orient::H ? grid.width() : grid.height()) - 0.5;
    if (c < 0.5 || c > hi) {
      c = std::clamp(c, 0.5, hi);
      s.v = 0.0;
    }
  }
  s.omega = 0.0;
}

}  // namespace

void ideal_advance(const Grid& grid, const Limits& lim, const MotionGoal& goal, double dt, VehicleState& s) {
  switch (goal.kind) {
    case MotionGoal::Kind::Hold:
      s.v = 0.0;
      s.omega = 0.0;
      return;
    case MotionGoal::Kind::Translate: {
      if (lim.unit_time) {
        unit_time_advance(grid, lim, goal, dt, s);
        return;
      }
      const Axis1D ax{lim.v_max, lim.u_max};
      const bool along_x = goal.axis == Orient::H;
      const double pos = along_x ? s.x : s.y;
      const double tgt = along_x ? goal.x : goal.y;
      Phase1D p{goal.sign * grid.ahead(pos, tgt, goal.sign), s.v};
      double moved = bang_bang_advance_inline(p, ax, dt);
      const bool weak = limit_braking(s.v, goal.brake_fraction, lim, dt, p, moved);
      if (along_x) {
        s.x = grid.wrap_coord(s.x + moved);
      } else {
        s.y = grid.wrap_coord(s.y + moved);
      }
      if (!weak && p.e == 0.0 && p.v == 0.0) {  // snapped onto the target: use its exact coordinate
        if (along_x) s.x = goal.x; else s.y = goal.y;
      }
      s.v = p.v;
      s.omega = 0.0;
      return;
    }
    case MotionGoal::Kind::Rotate: {
      if (lim.unit_time) {
        unit_time_advance(grid, lim, goal, dt, s);
        return;
      }
      const Axis1D ax{lim.omega_max, lim.alpha_max};
      Phase1D p{goal.theta - s.theta, s.omega};
      s.theta += bang_bang_advance_inline(p, ax, dt);
      if (p.e == 0.0 && p.v == 0.0) s.theta = goal.theta;
      s.omega = p.v;
      s.v = 0.0;
      return;
    }
    case MotionGoal::Kind::Throttle:
      throttle_advance(grid, lim, goal, dt, s);
      return;
  }
}

void IdealDynamics::step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) {
  step_vehicles(goals, dt, states, 0, states.size());
}

void IdealDynamics::step_vehicles(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states,
                                  std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i)
    if (!ideal_rest_step(def_.limits, goals[i], states[i])) ideal_advance(def_.grid, def_.limits, goals[i], dt, states[i]);
}

}  // namespace hw
