#pragma once
/// \file "Box2D alone": the cost floor of any Box2D-backed run. A bare zero-gravity b2World with one
/// 0.7 x 0.5 box per random cell, cruising and re-pushed by forces every step, nothing of ours around it
/// (no planner, controller, seam or contact bookkeeping). `highways bench` times it in the same process as
/// the whole run, so that the ratio of the two is one measurement. No Box2D types in this header.
#include <cstdint>

namespace hw {

/// What the reference world is made of.
struct Box2dAloneDef {
  int grid = 50;               ///< side L of the square of cells the boxes start in, cells (1 Box2D metre each)
  long boxes = 625;            ///< number of boxes, one per distinct random cell (at most L*L)
  double length = 0.7;         ///< box length, cells
  double width = 0.5;          ///< box width, cells
  double speed = 1.0;          ///< cruise speed along +x of every box, cells/s (all equal: they never touch)
  double dt = 0.01;            ///< step, s
  int velocity_iterations = 8; ///< Box2D velocity iterations
  int position_iterations = 3; ///< Box2D position iterations
  std::uint64_t seed = 1;      ///< cells and headings (0 or pi/2, random per box)
};

/// Builds the world of `def` and steps it for `seconds` of simulated time; returns the number of steps done.
/// Every step each box gets a force m*kd*(speed - v) along x (kd = 0.4/dt) and a zero torque.
long box2d_alone_run(const Box2dAloneDef& def, double seconds);

}  // namespace hw
