#pragma once
/// \file The force law of the Box2D backend (no Box2D types): each degree of freedom of a rigid body
/// follows a reference state that is advanced with the exact bang-bang profile. The command is the
/// reference's discrete acceleration (feed-forward) plus PD feedback on the tracking error, saturated.

namespace hw {

/// Gains and saturation of the tracking law (defaults: critically damped-ish, time constant ~0.07 s).
struct TrackingGains {
  double pos_gain = 400.0;           ///< kp on the position error, 1/s^2
  double vel_gain = 40.0;            ///< kd on the velocity error, 1/s
  double heading_gain = 400.0;       ///< kp on the heading error, 1/s^2
  double heading_rate_gain = 40.0;   ///< kd on the rotational speed error, 1/s
  double margin = 0.25;              ///< saturation at m*u_max*(1+margin) and I*alpha_max*(1+margin), fraction
};

/// Acceleration command of one degree of freedom, units/s^2, clamped to [-limit, limit]:
/// a = (rate_next - rate_prev) / dt + kp * err + kd * (rate_prev - rate).
/// `err` = reference - body position now; `rate_prev` = the reference's mean rate over the step just done,
/// `rate_next` = its mean rate over the coming step; `rate` = the body's rate (Box2D: its mean over the step
/// just done, since the integrator is symplectic Euler). With zero error the body reproduces the reference
/// exactly at every step end.
inline double tracking_accel(double err, double rate_prev, double rate_next, double rate, double dt, double kp,
                             double kd, double limit) {
  const double a = (rate_next - rate_prev) / dt + kp * err + kd * (rate_prev - rate);
  return a < -limit ? -limit : (a > limit ? limit : a);
}

}  // namespace hw
