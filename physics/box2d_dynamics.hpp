#pragma once
/// \file Box2D backend: every vehicle is a dynamic rigid body in one zero-gravity b2World, moved only by
/// forces and torques from a tracking law around the exact bang-bang profile (see box2d_controller.hpp).
/// Box2D types stay in the .cpp (this header is included by the factory).
#include <memory>
#include <string>
#include <vector>

#include "physics/box2d_controller.hpp"
#include "src/core/dynamics.hpp"
#include "src/core/param_set.hpp"

namespace hw {

/// Parameters of the Box2D backend (keys of the scenario's `physics:` block besides dt).
const std::vector<ParamSpec>& box2d_param_specs();

/// Why Box2D cannot simulate `def` faithfully ("" if it can): it silently clamps a body's motion to
/// b2_maxTranslation (2 cells) and b2_maxRotation (pi/2) per step, so v_max*dt and omega_max*dt must stay well below.
std::string box2d_def_problem(const DynamicsDef& def);

/// Rigid-body dynamics with Box2D 2.4; contacts counted in the plane and across the torus seam.
/// Blocked cells are static boxes (contacts with them counted separately).
class Box2dDynamics final : public Dynamics {
 public:
  /// A backend for the world `def` with parameters from `params` (see box2d_param_specs()); throws InputError.
  Box2dDynamics(const DynamicsDef& def, const ParamSet& params);
  /// Destroys the world.
  ~Box2dDynamics() override;
  /// "box2d".
  std::string_view name() const override { return "box2d"; }
  /// Creates the world and one body per vehicle at its initial state (at rest).
  void reset(std::span<const VehicleState> initial) override;
  /// Applies the tracking forces, steps the world by dt, wraps bodies across the seam, reads the poses back.
  void step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) override;
  /// Contacts between vehicles that began so far (plane and seam).
  long vehicle_contacts() const override;
  /// Contacts between a vehicle and an obstacle (static box of a blocked cell) that began so far.
  long obstacle_contacts() const override;
  /// 1e-3 cells (positions track the reference to about 1e-5 cells), or with sensor noise 3 standard deviations
  /// of the filtered pose estimate (docs/dynamics.md, "Sensor noise"), cells (rad).
  double arrive_tol() const override { return arrive_tol_; }
  /// 1e-3 cells/s (rad/s): reported speeds are end-of-step speeds, ~0 at the reference's arrival; with sensor
  /// noise 10 standard deviations of the filtered estimate per second, cells/s (rad/s).
  double rest_tol() const override { return rest_tol_; }
  /// Wall time spent inside b2World::Step so far, s.
  double engine_time_s() const override { return engine_time_s_; }
  /// Largest force magnitude per axis commanded so far divided by m*u_max (1 + margin at saturation).
  double peak_force_ratio() const { return peak_force_ratio_; }
  /// Vehicle body-steps that Box2D integrated so far (awake bodies; vehicles resting on their goal sleep).
  long awake_body_steps() const { return awake_body_steps_; }
  /// Contact pairs (overlapping fattened AABBs) in Box2D's contact list now, touching or not.
  long contact_pairs() const;
  /// Adds every body's pose, velocities (exact float bits) and sleep flag, the tracking references, Box2D's contact list
  /// (flags, manifolds with point ids and warm-start impulses), the broad phase's fat AABBs in tree order, the
  /// contact monitor's state and the awake-body and peak-force counters to `h`.
  void hash_state(StateHasher& h) const override;
  /// Test seam: overwrites vehicle `i`'s body velocity (cells/s, rad/s) without touching its tracking reference.
  void set_body_velocity_for_test(int i, double vx, double vy, double omega);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double engine_time_s_ = 0.0;
  double peak_force_ratio_ = 0.0;
  double arrive_tol_ = kNominalTol;  // see arrive_tol(), cells (rad)
  double rest_tol_ = kNominalTol;    // see rest_tol(), cells/s (rad/s)
  static constexpr double kNominalTol = 1e-3;  // arrival and rest tolerance without sensor noise
  long awake_body_steps_ = 0;
};

}  // namespace hw
