#include "src/core/bang_bang.hpp"
#include "src/core/bang_bang_step.hpp"

#include <algorithm>
#include <cmath>

namespace hw {
using namespace bang_bang_detail;


double bang_bang_command(Phase1D s, Axis1D a) { return segment(s, a).u; }

double bang_bang_advance(Phase1D& s, Axis1D a, double dt) { return bang_bang_advance_inline(s, a, dt); }

double rest_to_rest_time(double distance, Axis1D a) {
  distance = std::abs(distance);
  if (distance <= 0.0) return 0.0;
  const double d_cruise = a.v_max * a.v_max / a.u_max;  // distance to reach v_max and stop again
  if (distance >= d_cruise) return distance / a.v_max + a.v_max / a.u_max;
  return 2.0 * std::sqrt(distance / a.u_max);
}

double time_to_target(Phase1D s, Axis1D a) {
  double total = 0.0;
  for (int iter = 0; iter < kMaxSegments; ++iter) {
    const Segment g = segment(s, a);
    if (g.duration <= 0.0) break;
    const double dx = s.v * g.duration + 0.5 * g.u * g.duration * g.duration;
    s.v += g.u * g.duration;
    s.e -= dx;
    total += g.duration;
    if (std::abs(s.v) < kEps && std::abs(s.e) < kArriveEps) break;
  }
  return total;
}

}  // namespace hw
