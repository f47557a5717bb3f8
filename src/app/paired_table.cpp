#include "src/app/paired_table.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "src/core/input_error.hpp"

namespace hw {
namespace {

bool number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

std::string fmt(double v, int digits = 6) {
  if (std::isnan(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

int need(const Table& t, const std::string& col, const char* what) {
  const int k = t.column(col);
  if (k < 0) throw InputError(what, 0, 0, "no column '" + col + "' in the results");
  return k;
}

}  // namespace

std::vector<PairedRow> paired_rows(const Table& results, const PlotSpec& plot, const std::string& y,
                                   const std::string& a, const std::string& b, const std::string& pair_on) {
  std::vector<int> scol;
  for (const auto& c : plot.series) scol.push_back(need(results, c, "series"));
  const int xcol = need(results, plot.x, "x"), ycol = need(results, y, "y"), pcol = need(results, pair_on, "pair on");
  const int ecol = results.column("error");
  // label -> x -> pairing value -> y
  std::map<std::string, std::map<double, std::map<std::string, double>>> data;
  for (const auto& row : results.rows) {
    if (ecol >= 0 && !row[ecol].empty()) continue;
    double x = 0, v = 0;
    if (!number(row[xcol], x) || !number(row[ycol], v)) continue;
    std::vector<std::string> key;
    for (int k : scol) key.push_back(row[k]);
    data[series_label(plot.series, key)][x][row[pcol]] = v;
  }
  auto known = [&](const std::string& label) {
    if (data.count(label)) return;
    std::string list;
    for (const auto& [l, _] : data) list += (list.empty() ? "" : ", ") + l;
    throw InputError("compare", 0, 0, "no line '" + label + "' in the results (lines: " + list + ")");
  };
  known(a);
  if (b != kNextBest) known(b);
  std::vector<PairedRow> out;
  for (const auto& [x, a_runs] : data[a]) {
    std::string other = b;
    if (b == kNextBest) {
      double best = -INFINITY;
      other.clear();
      for (const auto& [label, by_x] : data) {
        if (label == a || !by_x.count(x)) continue;
        std::vector<double> ys;
        for (const auto& [_, v] : by_x.at(x)) ys.push_back(v);
        const double m = mean_ci95(ys).mean;
        if (m > best) {
          best = m;
          other = label;
        }
      }
      if (other.empty()) continue;
    }
    const auto& bx = data[other];
    if (!bx.count(x)) continue;
    std::vector<double> ya, yb;
    for (const auto& [seed, v] : a_runs) {
      const auto it = bx.at(x).find(seed);
      if (it == bx.at(x).end()) continue;
      ya.push_back(v);
      yb.push_back(it->second);
    }
    if (ya.empty()) continue;
    PairedRow r;
    r.x = x;
    r.a = a;
    r.b = other;
    r.a_ci = mean_ci95(ya);
    r.b_ci = mean_ci95(yb);
    r.diff = paired_diff_ci95(ya, yb);
    out.push_back(r);
  }
  return out;
}

Table paired_table(const std::vector<PairedRow>& rows, const std::string& x_name) {
  Table t;
  t.columns = {x_name, "a", "b", "n", "a_mean", "a_ci95", "b_mean", "b_ci95", "diff_mean", "diff_ci95", "diff_lo",
               "diff_hi", "significant"};
  for (const auto& r : rows) {
    t.rows.push_back({fmt(r.x), r.a, r.b, std::to_string(r.diff.n), fmt(r.a_ci.mean), fmt(r.a_ci.half),
                      fmt(r.b_ci.mean), fmt(r.b_ci.half), fmt(r.diff.mean), fmt(r.diff.half), fmt(r.diff.lo()),
                      fmt(r.diff.hi()), r.diff.excludes_zero() ? "yes" : "no"});
  }
  return t;
}

std::string paired_markdown(const std::vector<PairedRow>& rows, const std::string& x_name, const std::string& y,
                            int digits) {
  std::ostringstream m;
  m << "| " << x_name << " | n | A | " << y << " A (mean ± 95 % CI) | B | " << y
    << " B (mean ± 95 % CI) | A − B paired (mean ± 95 % CI) | significant |\n";
  m << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const bool sig = r.diff.excludes_zero();
    const std::string d = fixed(r.diff.mean, digits) + " ± " + fixed(r.diff.half, digits);
    m << "| " << fmt(r.x) << " | " << r.diff.n << " | " << r.a << " | " << fixed(r.a_ci.mean, digits) << " ± "
      << fixed(r.a_ci.half, digits) << " | " << r.b << " | " << fixed(r.b_ci.mean, digits) << " ± "
      << fixed(r.b_ci.half, digits) << " | " << (sig ? "**" + d + "**" : d) << " | " << (sig ? "yes" : "no")
      << " |\n";
  }
  return m.str();
}

}  // namespace hw
