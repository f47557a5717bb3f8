#include "physics/box2d_controller.hpp"

#include <algorithm>

namespace hw {

double tracking_accel(double err, double rate_prev, double rate_next, double rate, double dt, double kp, double kd,
                      double limit) {
  const double a = (rate_next - rate_prev) / dt + kp * err + kd * (rate_prev - rate);
  return std::clamp(a, -limit, limit);
}

}  // namespace hw
