#pragma once
/// \file Model mismatch of the Box2D backend (no Box2D types): how each simulated body differs from the body the
/// tracking law assumes (payload, drag, actuation delay, sensor noise, weaker motors). Keys of the `physics:` block;
/// each takes a number (every vehicle), a list (vehicle i takes element i mod its length) or `{spread: [lo, hi]}`
/// (one uniform draw per vehicle from a stream of the scenario seed). All defaults keep the nominal body.
#include <cstdint>
#include <string>
#include <vector>

#include "src/core/param_set.hpp"

namespace hw {

/// One vehicle's mismatch (the defaults are the body the controller assumes).
struct Mismatch {
  double mass_scale = 1.0;         ///< body mass and rotational inertia relative to the controller's, factor
  double linear_damping = 0.0;     ///< Box2D linear damping of the body, 1/s
  double angular_damping = 0.0;    ///< Box2D angular damping of the body, 1/s
  int delay_steps = 0;             ///< forces and torques act this many physics steps after they are commanded
  double position_noise = 0.0;     ///< standard deviation of the position the controller reads, per axis, cells
  double heading_noise = 0.0;      ///< standard deviation of the heading the controller reads, rad
  double force_limit_scale = 1.0;  ///< actuator limit relative to the controller's saturation m*u_max*(1+margin)
  /// True when this is the nominal body (every field at its default).
  bool nominal() const;
};

/// Declarations of the mismatch keys (each also accepts a list or `KEY.spread`).
const std::vector<ParamSpec>& mismatch_param_specs();

/// The `KEY.spread` spellings of the mismatch keys (for unknown-key checks).
const std::vector<ParamSpec>& mismatch_spread_specs();

/// Throws InputError (at the value's file:line:col) for any invalid mismatch entry of `params`: out of range,
/// a non-integer delay, an empty list, a spread that is not [lo, hi] with lo <= hi.
void check_mismatch(const ParamSet& params);

/// The largest value key `key` (a mismatch key) takes for any vehicle: the number, the largest list element or the
/// spread's hi; 0 when absent.
double mismatch_max(const ParamSet& params, const std::string& key);

/// Per-vehicle values for `n` vehicles. Spread draws come from one stream seeded by `seed`, key by key in the order
/// of mismatch_param_specs(), vehicle by vehicle (delay_steps draws an integer in [lo, hi]); throws InputError.
std::vector<Mismatch> resolve_mismatch(const ParamSet& params, int n, std::uint64_t seed);

}  // namespace hw
