#pragma once
/// \file Continuous vehicle state and the motion goal the controller hands to a dynamics backend.
#include <cstdint>

#include "src/core/discrete.hpp"

namespace hw {

/// Continuous state of one vehicle (cells, radians, seconds).
struct VehicleState {
  double x = 0.5;      ///< position x, cells (wrapped into [0, L) on a torus)
  double y = 0.5;      ///< position y, cells
  double theta = 0.0;  ///< heading in [0, pi/2], rad: 0 drives along x (H), pi/2 along y (V)
  double v = 0.0;      ///< linear speed along the heading axis, cells/s (signed: drives both ways)
  double omega = 0.0;  ///< rotational speed, rad/s
};

/// What the controller asks of one vehicle during one physics step.
struct MotionGoal {
  /// Kind of motion.
  enum class Kind : std::uint8_t {
    Hold,       ///< stay at rest at (x, y) with heading theta
    Translate,  ///< drive along `axis` to rest at (x, y)
    Rotate,     ///< turn in place at (x, y) to rest at heading theta
    Throttle,   ///< fault (stuck throttle): accelerate at u-bar along `axis` toward `sign` up to v-bar, never stop
  };
  Kind kind = Kind::Hold;   ///< kind of motion
  Orient axis = Orient::H;  ///< axis of travel for Translate (H: along x, V: along y)
  int sign = 1;             ///< direction of travel for Translate along the axis: +1 or -1
  double x = 0.5;           ///< target point x (a cell centre), cells
  double y = 0.5;           ///< target point y, cells
  double theta = 0.0;       ///< target heading, rad (0 or pi/2)
  /// Fault (no brakes): the deceleration the drive can deliver, as a fraction of u-bar (1 = intact brakes).
  double brake_fraction = 1.0;
};

/// Heading angle of an orientation class, rad.
inline double orient_angle(Orient r) { return r == Orient::H ? 0.0 : 1.5707963267948966; }
/// Orientation class of a heading: H when theta < pi/4.
inline Orient orient_of(double theta) { return theta < 0.7853981633974483 ? Orient::H : Orient::V; }

}  // namespace hw
