#pragma once
/// \file Where the grid and the text band go in a frame, and the cell -> pixel mapping.
namespace hw {

/// Placement of a W x H grid in a width x height frame: a text band at the top, the grid below it (square cells).
struct FrameLayout {
  int width = 0;      ///< frame width, pixels
  int height = 0;     ///< frame height, pixels
  int grid_w = 1;     ///< grid columns, cells
  int grid_h = 1;     ///< grid rows, cells
  double band = 0.0;  ///< height of the text band at the top, pixels
  double x0 = 0.0;    ///< pixel x of the grid's left edge
  double y0 = 0.0;    ///< pixel y of the grid's top edge (y grows downwards)
  double cell = 1.0;  ///< side of one cell, pixels
  /// Pixel x of cell coordinate x.
  double px(double x) const { return x0 + x * cell; }
  /// Pixel y of cell coordinate y (cell y grows upwards, pixel y downwards).
  double py(double y) const { return y0 + (grid_h - y) * cell; }
  /// Pixel column of the centre of cell column i.
  int centre_px(int i) const { return static_cast<int>(px(i + 0.5)); }
  /// Pixel row of the centre of cell row j.
  int centre_py(int j) const { return static_cast<int>(py(j + 0.5)); }
};

/// The layout of a grid_w x grid_h grid in a width x height frame (band = height/16, margin = height/128),
/// centred in the space below the band.
FrameLayout frame_layout(int width, int height, int grid_w, int grid_h);

}  // namespace hw
