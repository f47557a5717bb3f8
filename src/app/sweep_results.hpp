#pragma once
/// \file Sweep results: the run table (results.csv), the per-line summary over seeds (summary.csv), the
/// sweep manifest (sweep.json) and merging run JSON files written by emitted jobs.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "src/app/sweep_plot.hpp"
#include "src/app/sweep_spec.hpp"

namespace hw {

/// A table of text cells with named columns.
struct Table {
  std::vector<std::string> columns;            ///< column names
  std::vector<std::vector<std::string>> rows;  ///< one entry per column in each row
  /// Index of column `name`, or -1.
  int column(const std::string& name) const;
};

/// One run as recorded in the manifest and the results.
struct RunRecord {
  int id = 0;                                               ///< run number
  std::vector<std::pair<std::string, std::string>> values;  ///< swept key -> value
  nlohmann::json json;                                      ///< the run JSON (null when missing)
  std::string error;                                        ///< why there is no JSON ("" when there is)
};

/// Flattens a JSON object into dotted column names and text values (numbers exact, strings as is).
std::vector<std::pair<std::string, std::string>> flatten_json(const nlohmann::json& j);

/// results.csv: columns run, sweep.KEY for every swept key, every run JSON field (dotted), error.
Table results_table(const std::vector<std::string>& swept_keys, const std::vector<RunRecord>& runs);

/// Series columns used when the plot spec names none: every swept key except seed and the x column.
std::vector<std::string> default_series(const std::vector<std::string>& swept_keys, const std::string& x);

/// Name of a line for its series values (planner names as is, congestion.enabled as "+CA", others key=value).
std::string series_label(const std::vector<std::string>& columns, const std::vector<std::string>& values);

/// summary.csv: one row per (series, x) with n and mean/std/ci95/min/max of every y column over the other axes (seeds);
/// Y_ci95 is the t-based 95 % half-width t(0.975, n-1)·s/√n over the n non-empty values of that cell (empty when n < 2).
/// Rows with an error are left out; series in first-appearance order, x ascending.
Table summary_table(const Table& results, const PlotSpec& plot);

/// CSV text of a table (RFC 4180 quoting).
std::string csv_text(const Table& t);

/// Parses CSV text (as written by csv_text); throws std::runtime_error when malformed.
Table parse_csv(const std::string& text);

/// File name of run `id` inside DIR/runs, zero-padded to the width of `total`.
std::string run_file_name(int id, int total);

/// The manifest sweep.json describing the sweep and its runs (commands included when `commands` is given).
nlohmann::json manifest_json(const SweepSpec& spec, const std::vector<SweepRun>& runs, int total,
                             const std::vector<std::string>& commands);

/// Reads DIR/sweep.json (if present) and every run JSON under DIR/runs (or DIR); fills the swept keys, the
/// plot spec and the runs. Throws InputError when DIR holds nothing to merge.
std::vector<RunRecord> read_sweep_dir(const std::string& dir, std::vector<std::string>& swept_keys, PlotSpec& plot);

/// The plot of column `y` from a summary table: one line per series at its means, error bars mean ± Y_ci95.
PlotDef summary_plot(const Table& summary, const PlotSpec& plot, const std::string& y, const std::string& title);

/// Writes DIR/results.csv, DIR/summary.csv and one PNG per plot.y column (DIR/<y>.png); returns the PNGs written.
/// Prints a warning and skips the PNGs when gnuplot is unavailable. `title` heads the plots.
std::vector<std::string> write_sweep_outputs(const std::string& dir, const std::vector<std::string>& swept_keys,
                                             const PlotSpec& plot, const std::vector<RunRecord>& runs,
                                             const std::string& title);

}  // namespace hw
