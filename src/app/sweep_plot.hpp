#pragma once
/// \file Line plots as PNG through gnuplot (pngcairo terminal, falling back to png), run via popen.
#include <string>
#include <vector>

namespace hw {

/// One line of a plot; lo/hi (same length as y, or empty) draw the spread as error bars.
struct PlotLine {
  std::string title;       ///< legend entry
  std::vector<double> x;   ///< x values
  std::vector<double> y;   ///< y values
  std::vector<double> lo;  ///< lower end of the spread (optional)
  std::vector<double> hi;  ///< upper end of the spread (optional)
};

/// A whole plot.
struct PlotDef {
  std::string title;             ///< heading
  std::string xlabel;            ///< x axis label
  std::string ylabel;            ///< y axis label
  bool logx = false;             ///< logarithmic x axis
  bool logy = false;             ///< logarithmic y axis
  bool y_from_zero = false;      ///< start the y axis at 0
  std::vector<PlotLine> lines;   ///< the lines
};

/// The gnuplot script that draws `plot` into `png_path` with the given terminal (data inline).
std::string gnuplot_script(const PlotDef& plot, const std::string& png_path, const std::string& terminal);

/// Draws the plot into `png_path` (written atomically); returns false with a reason in `error` on failure.
bool write_plot_png(const PlotDef& plot, const std::string& png_path, std::string& error);

}  // namespace hw
