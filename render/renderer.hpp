#pragma once
/// \file Draws a SceneView into an RGBA image with OpenGL on an off-screen OSMesa context.
#include <memory>
#include <vector>

#include "render/frame_layout.hpp"
#include "render/image.hpp"
#include "render/osmesa_context.hpp"
#include "render/scene_view.hpp"

namespace hw {

/// Colour of empty cells and of the frame around the grid.
inline constexpr Rgba kBackground{248, 248, 248, 255};
/// Colour of blocked (obstacle) cells.
inline constexpr Rgba kBlocked{64, 64, 72, 255};
/// Colour of reserved cells (drawn over the trajectories, as in the paper's platform view).
inline constexpr Rgba kReserved{70, 200, 80, 200};
/// Colour of grid lines.
inline constexpr Rgba kGridLine{210, 210, 214, 255};
/// Colour of overlay text.
inline constexpr Rgba kText{25, 25, 30, 255};
/// Default trajectory colour.
inline constexpr Rgba kTrajectory{40, 60, 130, 255};
/// Outline of a vehicle that broke a safety invariant (SceneVehicle::violating).
inline constexpr Rgba kViolating{230, 20, 20, 255};

/// Width of a trajectory line per trajectory through the cell, cells.
inline constexpr double kWidthPerTrajectory = 0.03;
/// Largest trajectory line width, cells.
inline constexpr double kMaxTrajectoryWidth = 0.45;

/// A renderer with its own GL context; draw() may be called for any number of frames of its size.
class Renderer {
 public:
  /// A renderer of width x height pixels (both > 0); throws std::runtime_error if no GL context can be made.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the scene; the returned image stays valid until the next draw().
  const Image& draw(const SceneView& view);
  /// Where the grid of `view` lands in this renderer's frames.
  FrameLayout layout(const SceneView& view) const;

  /// Width, pixels.
  int width() const { return width_; }
  /// Height, pixels.
  int height() const { return height_; }

 private:
  struct Vertex {
    float x, y;
    std::uint8_t r, g, b, a;
  };
  void build(const SceneView& view, const FrameLayout& l);
  void flush(const std::vector<Vertex>& v, std::size_t first, std::size_t last);

  int width_;
  int height_;
  OsmesaContext ctx_;
  Image image_;
  std::vector<Vertex> world_;    // triangles, pixel coordinates (grid area, scissored)
  std::vector<Vertex> overlay_;  // triangles, pixel coordinates (whole frame)
  std::size_t split_ = 0;        // world_[split_, split2_) is the blended (reserved) pass
  std::size_t split2_ = 0;
  std::vector<int> counts_;      // trajectories through each cell
  std::vector<int> stamp_;       // last polyline that counted a cell
  std::vector<double> widths_;   // per cell: trajectory line width, cells
  std::vector<std::uint8_t> halfedges_;  // per cell: half-edges used by trajectories (1 E, 2 W, 4 N, 8 S)
};

}  // namespace hw
