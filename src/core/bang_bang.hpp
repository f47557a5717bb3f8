#pragma once
/// \file Time-optimal (bang-bang) control of one degree of freedom of a double integrator with
/// |v| <= v_max and |u| <= u_max, driving to rest at a target: at most two switches.

namespace hw {

/// Speed and acceleration bounds of one degree of freedom.
struct Axis1D {
  double v_max = 1.0;  ///< speed limit, units/s
  double u_max = 1.0;  ///< acceleration limit, units/s^2
};

/// State of one degree of freedom relative to its target.
struct Phase1D {
  double e = 0.0;  ///< remaining signed distance to the target (target - position), units
  double v = 0.0;  ///< velocity, units/s
};

/// Acceleration the optimal feedback law commands now, units/s^2 (0 when at rest on the target).
double bang_bang_command(Phase1D s, Axis1D a);

/// Advances the state exactly (phase by phase, switches inside the step included) by dt seconds;
/// returns the distance moved, units. Snaps to rest on the target when it is reached.
double bang_bang_advance(Phase1D& s, Axis1D a, double dt);

/// Minimum time from rest to rest over a distance, seconds.
double rest_to_rest_time(double distance, Axis1D a);

/// Minimum time to come to rest on the target from state s, seconds.
double time_to_target(Phase1D s, Axis1D a);

/// Braking distance at full deceleration from speed v, units (non-negative).
inline double braking_distance(double v, Axis1D a) { return v * v / (2.0 * a.u_max); }

}  // namespace hw
