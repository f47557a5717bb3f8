#pragma once
/// \file A plain description of one picture of the grid world (no dependency on the simulator): what the
/// Renderer draws. Coordinates are in cells (x right, y up, cell (i, j) spans [i, i+1] x [j, j+1]).
#include <cstdint>
#include <string>
#include <vector>

namespace hw {

/// An 8-bit RGBA colour.
struct Rgba {
  std::uint8_t r = 0;    ///< red, 0..255
  std::uint8_t g = 0;    ///< green, 0..255
  std::uint8_t b = 0;    ///< blue, 0..255
  std::uint8_t a = 255;  ///< opacity, 0..255
  /// Equality of all four channels.
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

/// A point in cell coordinates.
struct ScenePoint {
  double x = 0.0;  ///< cells
  double y = 0.0;  ///< cells
};

/// A vehicle: an oriented rectangle with a mark at its front end.
struct SceneVehicle {
  double x = 0.5;       ///< centre x, cells
  double y = 0.5;       ///< centre y, cells
  double theta = 0.0;   ///< heading of the long axis, rad (0 = along x)
  double length = 0.7;  ///< along the heading, cells
  double width = 0.5;   ///< across the heading, cells
  int front = 1;        ///< +1: the front is at +heading, -1: at -heading (vehicles drive both ways)
  Rgba color;           ///< body colour
  bool violating = false;  ///< drawn with a red outline: it broke a safety invariant (I2/I3) in this frame
};

/// A target cell, drawn as a square outline larger than a vehicle.
struct SceneTarget {
  int i = 0;    ///< column, cells
  int j = 0;    ///< row, cells
  Rgba color;   ///< outline colour (the vehicle's)
};

/// A filled cell (used by maps, e.g. the highway map).
struct SceneCellFill {
  int i = 0;   ///< column, cells
  int j = 0;   ///< row, cells
  Rgba color;  ///< fill colour
};

/// A polyline, drawn with an arrowhead at its last point.
struct ScenePolyline {
  std::vector<ScenePoint> points;  ///< vertices in order; consecutive points are unwrapped (no jump across a seam)
  Rgba color;                      ///< line colour
  double width = 0.0;              ///< line width, cells; 0 = proportional to the trajectories through each cell
  bool arrow = true;               ///< draw an arrowhead at the end
};

/// Everything one frame shows.
struct SceneView {
  int width = 1;                        ///< columns of the grid, cells
  int height = 1;                       ///< rows of the grid, cells
  bool wrap = true;                     ///< torus: objects crossing an edge reappear at the opposite one
  std::vector<std::uint8_t> blocked;    ///< width*height (row-major j*width+i) obstacle flags, or empty
  std::vector<std::uint8_t> reserved;   ///< width*height reserved-cell flags, or empty
  std::vector<SceneCellFill> fills;     ///< extra cell fills (under the grid lines)
  std::vector<ScenePolyline> paths;     ///< trajectories (and map arrows)
  std::vector<SceneTarget> targets;     ///< mission targets
  std::vector<SceneVehicle> vehicles;   ///< vehicles
  std::vector<std::string> overlay;     ///< text lines shown above the grid
};

}  // namespace hw
