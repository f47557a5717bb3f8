#pragma once
/// \file Dynamic limits and footprint of a vehicle (cells, seconds, radians).
#include <cmath>
#include <numbers>

namespace hw {

/// Bounds of the constrained double integrator, per degree of freedom.
struct Limits {
  double v_max = 1.0;                         ///< linear speed limit v-bar, cells/s
  double u_max = 1.0;                         ///< linear acceleration limit u-bar, cells/s^2
  double omega_max = 2.0 * std::numbers::pi;  ///< rotational speed limit omega-bar, rad/s
  double alpha_max = 2.0 * std::numbers::pi;  ///< rotational acceleration limit alpha-bar, rad/s^2
  bool unit_time = false;  ///< limits.accel: inf: moves at v-bar from rest, 1/v-bar a cell, every 90-degree turn 1 s
};

/// Rectangle of a vehicle: length along its heading, width across it.
struct Footprint {
  double length = 0.7;  ///< along the heading axis, cells
  double width = 0.5;   ///< across the heading axis, cells
  /// Half of the diagonal, cells: must stay below 0.5 so the vehicle can turn inside one cell.
  double half_diagonal() const { return 0.5 * std::hypot(length, width); }
};

}  // namespace hw
