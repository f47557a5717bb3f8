#pragma once
/// \file Paired comparisons of two lines of a sweep: per-seed differences of a y column at each x, with a t-based
/// 95 % interval of the mean difference ("significant" only when it excludes 0). See statistics.md.
#include <string>
#include <vector>

#include "src/app/sweep_results.hpp"
#include "src/core/stats.hpp"

namespace hw {

/// Stand-in for the second line: at each x, the best other line by mean (the runner-up when `a` leads).
inline constexpr const char* kNextBest = "next";

/// One x of a paired comparison.
struct PairedRow {
  double x = 0;          ///< x value
  std::string a;         ///< label of the first line
  std::string b;         ///< label of the second line (at this x, when b was "next")
  MeanCi a_ci;           ///< y of a over the paired seeds
  MeanCi b_ci;           ///< y of b over the paired seeds
  MeanCi diff;           ///< y(a) - y(b), seed by seed
};

/// Pairs the runs of line `a` with those of line `b` (series labels as in summary.csv, or kNextBest) on the
/// pairing column `pair_on` (default sweep.seed) at every x where both have runs; rows with an error are skipped.
/// Throws InputError when a column or a line is unknown.
std::vector<PairedRow> paired_rows(const Table& results, const PlotSpec& plot, const std::string& y,
                                   const std::string& a, const std::string& b,
                                   const std::string& pair_on = "sweep.seed");

/// The rows as CSV: x, a, b, n, a_mean, a_ci95, b_mean, b_ci95, diff_mean, diff_ci95, diff_lo, diff_hi, significant.
Table paired_table(const std::vector<PairedRow>& rows, const std::string& x_name);

/// The rows as a Markdown table (`digits` decimals), significant differences in bold.
std::string paired_markdown(const std::vector<PairedRow>& rows, const std::string& x_name, const std::string& y,
                            int digits = 3);

}  // namespace hw
