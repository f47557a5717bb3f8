#include "physics/ideal_dynamics.hpp"

#include "src/core/bang_bang.hpp"

namespace hw {

IdealDynamics::IdealDynamics(const DynamicsDef& def) : def_(def) {}

void IdealDynamics::reset(std::span<const VehicleState>) {}

void ideal_advance(const Grid& grid, const Limits& lim, const MotionGoal& goal, double dt, VehicleState& s) {
  switch (goal.kind) {
    case MotionGoal::Kind::Hold:
      s.v = 0.0;
      s.omega = 0.0;
      return;
    case MotionGoal::Kind::Translate: {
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
