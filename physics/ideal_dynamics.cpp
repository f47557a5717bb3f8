#include "physics/ideal_dynamics.hpp"

#include <cmath>
#include <numbers>

#include "src/core/bang_bang.hpp"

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
      const double moved = bang_bang_advance(p, ax, dt);
      if (along_x) {
        s.x = grid.wrap_coord(s.x + moved);
      } else {
        s.y = grid.wrap_coord(s.y + moved);
      }
      if (p.e == 0.0 && p.v == 0.0) {  // snapped onto the target: use its exact coordinate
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
      s.theta += bang_bang_advance(p, ax, dt);
      if (p.e == 0.0 && p.v == 0.0) s.theta = goal.theta;
      s.omega = p.v;
      s.v = 0.0;
      return;
    }
  }
}

void IdealDynamics::step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) {
  for (std::size_t i = 0; i < states.size(); ++i) ideal_advance(def_.grid, def_.limits, goals[i], dt, states[i]);
}

}  // namespace hw
