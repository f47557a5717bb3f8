#include "src/app/compare_command.hpp"

#include <cstdio>
#include <memory>

#include "src/app/paired_table.hpp"
#include "src/app/run_json.hpp"
#include "src/app/sweep_results.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

struct CompareArgs {
  std::string dir;
  std::string a;
  std::string b = kNextBest;
  std::string y;
  std::string pair_on = "sweep.seed";
  std::string csv;
  std::string markdown;
  int digits = 3;
};

int do_compare(const CompareArgs& args) {
  if (!args.csv.empty()) check_writable(args.csv, "--csv");
  if (!args.markdown.empty()) check_writable(args.markdown, "--markdown");
  std::vector<std::string> keys;
  PlotSpec plot;
  const std::vector<RunRecord> recs = read_sweep_dir(args.dir, keys, plot);
  const Table results = results_table(keys, recs);
  const std::string y = args.y.empty() ? (plot.y.empty() ? std::string("avg_speed") : plot.y.front()) : args.y;
  const auto rows = paired_rows(results, plot, y, args.a, args.b, args.pair_on);
  if (rows.empty()) throw InputError("compare", 0, 0, "'" + args.a + "' and '" + args.b + "' share no x and seed");
  const std::string md = paired_markdown(rows, plot.x, y, args.digits);
  if (!args.csv.empty()) write_file_atomic(args.csv, csv_text(paired_table(rows, plot.x)));
  if (!args.markdown.empty()) write_file_atomic(args.markdown, md);
  std::printf("%s", md.c_str());
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Paired per-seed difference of two lines of a sweep, with 95 % CIs");
  cmd->add_option("dir", a->dir, "Sweep output directory (sweep.json and runs/)")->required();
  cmd->add_option("--a", a->a, "First line, as labelled in summary.csv (e.g. 'aha' or 'aha +CA')")->required();
  cmd->add_option("--b", a->b, "Second line, or 'next' for the best other line at each x (default)");
  cmd->add_option("--y", a->y, "Column to compare (default: the sweep's first plot.y)");
  cmd->add_option("--pair-on", a->pair_on, "Column that pairs runs (default sweep.seed)");
  cmd->add_option("--csv", a->csv, "Write the table as CSV to FILE");
  cmd->add_option("--markdown", a->markdown, "Write the Markdown table to FILE");
  cmd->add_option("--digits", a->digits, "Decimals in the Markdown table (default 3)")->check(CLI::Range(0, 12));
  cmd->callback([a, &exit_code] { exit_code = do_compare(*a); });
}

}  // namespace hw
