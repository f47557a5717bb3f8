#include "src/app/sweep_plot.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace hw {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

int run_gnuplot(const std::string& script) {
  std::FILE* p = popen("gnuplot 2>/dev/null", "w");
  if (!p) return -1;
  std::fwrite(script.data(), 1, script.size(), p);
  return pclose(p);
}

}  // namespace

std::string gnuplot_script(const PlotDef& plot, const std::string& png_path, const std::string& terminal) {
  std::ostringstream s;
  s.precision(10);
  s << "set terminal " << terminal << " size 960,640\n";
  s << "set output " << quoted(png_path) << "\n";
  s << "set title " << quoted(plot.title) << " noenhanced\n";
  s << "set xlabel " << quoted(plot.xlabel) << " noenhanced\n";
  s << "set ylabel " << quoted(plot.ylabel) << " noenhanced\n";
  s << "set grid\nset key outside right top noenhanced\n";
  if (plot.logx) s << "set logscale x\n";
  if (plot.logy) s << "set logscale y\n";
  else if (plot.y_from_zero) s << "set yrange [0:*]\n";
  bool any = false;
  s << "plot ";
  for (std::size_t k = 0; k < plot.lines.size(); ++k) {
    const PlotLine& l = plot.lines[k];
    const bool bars = !l.lo.empty() && l.lo.size() == l.y.size() && l.hi.size() == l.y.size();
    s << (any ? ", " : "") << "'-' using 1:2" << (bars ? ":3:4 with yerrorlines" : " with linespoints") << " lw 2 pt 7 title "
      << quoted(l.title);
    any = true;
  }
  if (!any) s << "NaN notitle";
  s << "\n";
  for (const PlotLine& l : plot.lines) {
    const bool bars = !l.lo.empty() && l.lo.size() == l.y.size() && l.hi.size() == l.y.size();
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      s << l.x[i] << " " << l.y[i];
      if (bars) s << " " << l.lo[i] << " " << l.hi[i];
      s << "\n";
    }
    s << "e\n";
  }
  s << "unset output\n";
  return s.str();
}

bool write_plot_png(const PlotDef& plot, const std::string& png_path, std::string& error) {
  const std::string tmp = png_path + ".tmp.png";
  for (const char* term : {"pngcairo enhanced font \"sans,11\"", "png"}) {
    std::remove(tmp.c_str());
    const int rc = run_gnuplot(gnuplot_script(plot, tmp, term));
    std::error_code ec;
    if (rc == 0 && std::filesystem::file_size(tmp, ec) > 0 && !ec) {
      std::filesystem::rename(tmp, png_path, ec);
      if (ec) {
        error = "cannot write " + png_path + ": " + ec.message();
        std::remove(tmp.c_str());
        return false;
      }
      return true;
    }
  }
  std::remove(tmp.c_str());
  error = "gnuplot failed or is not installed (apt-get install gnuplot-nox)";
  return false;
}

}  // namespace hw
