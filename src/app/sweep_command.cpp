#include "src/app/sweep_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include "src/app/run_json.hpp"
#include "src/app/sweep_results.hpp"
#include "src/app/sweep_runner.hpp"
#include "src/app/sweep_spec.hpp"
#include "src/core/input_error.hpp"
#include "src/core/text_file.hpp"

namespace hw {
namespace fs = std::filesystem;
namespace {

struct SweepArgs {
  std::string sweep;
  std::string out;
  int jobs = 0;
  double warmup = -1;  // --warmup, s (-1: the scenario's own)
  std::string emit;
  std::string merge;
  bool resume = false;
  bool quiet = false;
};

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("highways") : p.string();
}

void make_out_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw InputError("--out", 0, 0, "'" + dir + "' is not a directory");
  fs::create_directories(fs::path(dir) / "runs", ec);
  if (ec) throw InputError("--out", 0, 0, "cannot create '" + dir + "/runs': " + ec.message());
}

std::string title_of(const std::string& file) { return fs::path(file).filename().string(); }

int report(const std::string& dir, const std::vector<RunRecord>& recs, const std::vector<std::string>& pngs) {
  int failed = 0;
  for (const auto& r : recs) failed += r.error.empty() ? 0 : 1;
  std::printf("%zu runs, %d without results; wrote %s/results.csv, %s/summary.csv", recs.size(), failed, dir.c_str(),
              dir.c_str());
  for (const auto& p : pngs) std::printf(", %s", p.c_str());
  std::printf("\n");
  if (failed) {
    for (const auto& r : recs) {
      if (!r.error.empty()) {
        std::cerr << "highways: run " << r.id << ": " << r.error << "\n";
        break;
      }
    }
  }
  return failed ? 1 : 0;
}

int do_merge(const SweepArgs& a) {
  std::vector<std::string> keys;
  PlotSpec plot;
  const std::vector<RunRecord> recs = read_sweep_dir(a.merge, keys, plot);
  std::string title = a.merge;
  std::error_code ec;
  if (fs::exists(fs::path(a.merge) / "sweep.json", ec)) {
    try {
      const std::string manifest = read_text_file((fs::path(a.merge) / "sweep.json").string(), "sweep manifest");
      title = title_of(nlohmann::json::parse(manifest).at("sweep_file").get<std::string>());
    } catch (const std::exception&) {
    }
  }
  const auto pngs = write_sweep_outputs(a.merge, keys, plot, recs, title);
  return report(a.merge, recs, pngs);
}

int do_sweep(const SweepArgs& a) {
  if (!a.merge.empty()) {
    if (!a.sweep.empty() || !a.emit.empty()) throw InputError("--merge", 0, 0, "--merge DIR takes no sweep file and no --emit-jobs");
    return do_merge(a);
  }
  if (a.sweep.empty()) throw InputError("sweep", 0, 0, "give a sweep file (or --merge DIR)");
  if (a.out.empty()) throw InputError("--out", 0, 0, "--out DIR is required");
  SweepSpec spec = load_sweep(a.sweep);
  std::vector<SweepRun> runs = expand_sweep(spec);
  if (a.warmup >= 0)  // --warmup S: every run averages over [S, end] (the scenario key `warmup`)
    for (SweepRun& r : runs) r.overrides.push_back({"warmup", std::to_string(a.warmup)});
  validate_sweep(spec, runs);
  if (spec.plot.series.empty()) {
    std::vector<std::string> keys;
    for (const auto& ax : spec.axes) keys.push_back(ax.key);
    spec.plot.series = default_series(keys, spec.plot.x);
  }
  const int total = static_cast<int>(runs.size());
  if (!a.emit.empty()) check_writable(a.emit, "--emit-jobs");
  make_out_dir(a.out);
  const fs::path dir = fs::absolute(a.out).lexically_normal();
  std::vector<std::string> commands;
  const std::string exe = self_exe();
  for (const auto& r : runs) {
    commands.push_back(run_command_line(exe, spec, r, (dir / "runs" / run_file_name(r.id, total)).string()));
  }
  write_file_atomic((dir / "sweep.json").string(), manifest_json(spec, runs, total, commands).dump(2) + "\n");
  if (!a.emit.empty()) {
    std::string text;
    for (const auto& c : commands) text += c + "\n";
    write_file_atomic(a.emit, text);
    std::printf("%d jobs written to %s; run them, then: highways sweep --merge %s\n", total, a.emit.c_str(),
                a.out.c_str());
    std::printf("  e.g. parallel --jobs %d < %s   or   sbatch --array=1-%d --wrap 'sed -n \"${SLURM_ARRAY_TASK_ID}p\" %s | bash'\n",
                default_jobs(), a.emit.c_str(), total, a.emit.c_str());
    return 0;
  }
  std::vector<RunJob> jobs;
  std::vector<int> index;
  for (const auto& r : runs) {
    const std::string jf = (dir / "runs" / run_file_name(r.id, total)).string();
    std::error_code ec;
    fs::remove(jf + ".error", ec);
    if (a.resume && fs::exists(jf, ec)) continue;
    jobs.push_back({spec.base, r.overrides, jf});
    index.push_back(r.id);
  }
  if (a.resume && jobs.size() < runs.size()) {
    std::fprintf(stderr, "highways: resuming: %zu of %d runs already done\n", runs.size() - jobs.size(), total);
  }
  const int threads = a.jobs > 0 ? a.jobs : default_jobs();
  const std::vector<RunOutcome> outs = run_jobs(jobs, threads, "sweep", !a.quiet);
  for (std::size_t k = 0; k < outs.size(); ++k) {
    if (!outs[k].ok) write_file_atomic(jobs[k].json_out + ".error", outs[k].error + "\n");
  }
  std::vector<std::string> keys;
  PlotSpec plot;
  const std::vector<RunRecord> recs = read_sweep_dir(dir.string(), keys, plot);
  const auto pngs = write_sweep_outputs(a.out, keys, plot, recs, title_of(spec.file));
  return report(a.out, recs, pngs);
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run every combination of a sweep file in parallel; results.csv and plots");
  cmd->add_option("sweep", args->sweep, "Sweep YAML file (base scenario + keys to sweep)");
  cmd->add_option("--out", args->out, "Output directory (results.csv, summary.csv, PNGs, runs/, sweep.json)");
  cmd->add_option("--jobs,-j", args->jobs, "Parallel runs (default: number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--emit-jobs", args->emit, "Write one `highways run` command per line to FILE instead of running");
  cmd->add_option("--merge", args->merge, "Collect DIR/runs/*.json into DIR/results.csv and plots");
  cmd->add_option("--warmup", args->warmup, "Average every run over [S, end] only (sets the scenario key warmup), s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", args->resume, "Skip runs whose JSON already exists in --out");
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  cmd->callback([args, &exit_code] { exit_code = do_sweep(*args); });
}

}  // namespace hw
