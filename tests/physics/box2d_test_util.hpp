#pragma once
// Helpers shared by the Box2D backend tests (box2d_dynamics_test.cpp, box2d_contacts_test.cpp).
#include <cstdint>
#include <utility>
#include <vector>

#include "src/core/dynamics.hpp"

namespace hw {

/// A torus of `size` x `size` cells with the given blocked cells (row-major, 1 = blocked) and default limits.
inline DynamicsDef def_of(int size, std::vector<std::uint8_t> blocked = {}) {
  DynamicsDef d;
  d.grid = Grid(size, true, std::move(blocked));
  return d;
}

/// Translate along x to the cell centre x (cells), heading H, in direction `sign`.
inline MotionGoal translate_x(double x, double y, int sign = 1) {
  return {MotionGoal::Kind::Translate, Orient::H, sign, x, y, 0.0};
}

/// Hold the vehicle where it is, heading H.
inline MotionGoal hold(const VehicleState& s) { return {MotionGoal::Kind::Hold, Orient::H, 1, s.x, s.y, 0.0}; }

}  // namespace hw
