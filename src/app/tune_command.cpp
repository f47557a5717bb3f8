#include "src/app/tune_command.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "planning/planner_factory.hpp"
#include "src/app/run_json.hpp"
#include "src/app/setup.hpp"
#include "src/app/sweep_runner.hpp"
#include "src/app/sweep_spec.hpp"
#include "src/app/tune_search.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace fs = std::filesystem;
namespace {

struct TuneArgs {
  std::string scenario;
  std::string planner;
  std::string params;
  std::string out;
  std::string markdown;
  int seeds = 3;
  int passes = 2;
  int refinements = 3;
  int starts = 1;
  std::uint64_t start_seed = 1;
  int jobs = 0;
  std::string objective = "avg_speed";  // run-JSON field maximised: avg_speed (cells/s) or throughput (missions/s)
  RunOptions opt;
  std::vector<std::string> includes;
  bool quiet = false;
  std::vector<std::string> argv;  // for the header comment
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, sep);) {
    while (!p.empty() && p.front() == ' ') p.erase(p.begin());
    while (!p.empty() && p.back() == ' ') p.pop_back();
    if (!p.empty()) out.push_back(p);
  }
  return out;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// Nested YAML block `planner: {P: {a: 1, congestion: {tau: 2}}}` in block style.
std::string fragment_yaml(const std::string& planner, const TunePoint& p) {
  YAML::Node root;
  for (const auto& [key, v] : p) {
    YAML::Node n = root["planner"][planner];
    const auto parts = split(key, '.');
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) n.reset(n[parts[k]]);
    n[parts.back()] = num(v);
  }
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

const ParamSpec* find_spec(const std::vector<ParamSpec>& specs, const std::string& key) {
  for (const auto& s : specs)
    if (key == s.key) return &s;
  return nullptr;
}

/// Unit of a tuning objective (a run-JSON field).
std::string objective_unit(const std::string& objective) { return objective == "throughput" ? "missions/s" : "cells/s"; }

int do_tune(const TuneArgs& a) {
  if (a.seeds < 1) throw InputError("--seeds", 0, 0, "must be at least 1");
  const std::string& obj = a.objective;
  const std::string unit = objective_unit(obj);
  // The scenario with the run options applied and the planner chosen; validated before any run.
  RunOptions opt = a.opt;
  opt.planner = a.planner;
  std::vector<Override> fixed;
  for (const auto& f : a.includes) {
    const auto ov = fragment_overrides(f);
    fixed.insert(fixed.end(), ov.begin(), ov.end());
  }
  for (const auto& o : overrides_of(opt)) fixed.push_back(o);
  const Scenario base = load_scenario(a.scenario, planner_catalog(), fixed);
  (void)make_simulator(base);
  const std::vector<ParamSpec> specs = planner_specs(a.planner);
  std::vector<TuneParam> params;
  const ParamSet eff = base.planner.effective(a.planner);
  for (const std::string& key : split(a.params, ',')) {
    const ParamSpec* s = find_spec(specs, key);
    if (!s) {
      std::string list;
      for (const auto& sp : specs) list += (list.empty() ? "" : ", ") + std::string(sp.key);
      throw InputError("--params", 0, 0, "planner '" + a.planner + "' has no parameter '" + key + "' (known: " + list + ")");
    }
    if (key == "congestion.enabled") throw InputError("--params", 0, 0, "'congestion.enabled' is a switch, not tunable");
    params.push_back({key, eff.get(*s), s->min, s->max});
  }
  if (params.empty()) throw InputError("--params", 0, 0, "name at least one parameter");
  check_writable(a.out, "--out");
  const std::string md = a.markdown.empty() ? fs::path(a.out).replace_extension(".md").string() : a.markdown;
  check_writable(md, "--markdown");

  const int threads = a.jobs > 0 ? a.jobs : default_jobs();
  int evals = 0;
  const auto t0 = std::chrono::steady_clock::now();
  TuneBatch batch = [&](const std::vector<TunePoint>& pts) {
    std::vector<RunJob> jobs;
    for (const auto& p : pts) {
      for (int s = 1; s <= a.seeds; ++s) {
        RunJob j{a.scenario, fixed, ""};
        for (const auto& [k, v] : p) j.overrides.push_back({"planner." + a.planner + "." + k, num(v)});
        j.overrides.push_back({"seed", std::to_string(s)});
        jobs.push_back(std::move(j));
      }
    }
    const auto outs = run_jobs(jobs, threads, "tune", false);
    std::vector<double> scores;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      double sum = 0;
      for (int s = 0; s < a.seeds; ++s) {
        const RunOutcome& o = outs[k * a.seeds + s];
        if (!o.ok) throw std::runtime_error("tune run failed: " + o.error);
        sum += o.json.at(obj).get<double>();
      }
      scores.push_back(sum / a.seeds);
      ++evals;
      if (!a.quiet) {
        std::string what;
        for (const auto& [kk, v] : pts[k]) what += (what.empty() ? "" : " ") + kk + "=" + num(v);
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "tune %s [%3d, %.0f s] %s -> %.4f %s\n", a.planner.c_str(), evals, el, what.c_str(),
                     scores.back(), unit.c_str());
      }
    }
    return scores;
  };
  const MultiStartOutcome multi = multi_start_search(params, batch, a.starts, a.start_seed, a.passes, a.refinements);
  const TuneOutcome& res = multi.best;
  auto point_text = [](const TunePoint& p) {
    std::string t;
    for (const auto& [k, v] : p) t += (t.empty() ? "" : ", ") + k + " " + num(v);
    return t;
  };
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string cmdline = "highways tune";
  for (const auto& s : a.argv) cmdline += " " + shell_quote(s);
  std::ostringstream y;
  y << "# Tuned by: " << cmdline << "\n";
  y << "# " << base.grid_size << "x" << base.grid_size << ", " << base.vehicle_count << " vehicles, " << base.duration
    << " s, dynamics " << base.dynamics << "; score = mean " << obj << " over seeds 1.." << a.seeds << "\n";
  y << "# defaults " << num(res.start_score) << " " << unit << " -> tuned " << num(res.best_score) << " " << unit << " ("
    << res.trace.size() << " points, " << res.trace.size() * a.seeds << " runs, " << num(wall) << " s wall)\n";
  if (multi.starts.size() > 1) {
    y << "# " << multi.starts.size() << " starts (--start-seed " << a.start_seed << "):\n";
    for (const TuneStart& st : multi.starts)
      y << "#   from " << point_text(st.start) << " (" << num(st.start_score) << ") -> " << point_text(st.best) << " ("
        << num(st.best_score) << ", " << st.passes << " passes)\n";
  }
  y << fragment_yaml(a.planner, res.best);
  std::ostringstream m;
  m << "### Tuned parameters: " << a.planner << "\n\n";
  const int rows = base.grid_height > 0 ? base.grid_height : base.grid_size;
  m << "Coordinate-wise line search on mean " << obj << " over seeds 1.." << a.seeds << " (" << base.grid_size << "x"
    << rows << (base.wrap ? " torus, " : " bounded grid, ") << base.vehicle_count << " vehicles";
  if (base.wrap) m << ", density " << num(base.vehicle_count / double(base.grid_size * rows));
  m << ", " << base.duration << " s simulated, dynamics " << base.dynamics << "). Command: `" << cmdline << "`\n\n";
  m << "| parameter | meaning | default | tuned |\n|---|---|---|---|\n";
  for (const auto& p : params) {
    const ParamSpec* s = find_spec(specs, p.key);
    m << "| `" << p.key << "` | " << (s ? s->doc : "") << " | " << num(res.start.at(p.key)) << " | **"
      << num(res.best.at(p.key)) << "** |\n";
  }
  m << "| " << obj << " (" << unit << ") | mean over seeds | " << num(res.start_score) << " | **" << num(res.best_score)
    << "** |\n\n";
  if (multi.starts.size() > 1) {
    m << "Starts (the defaults, then " << multi.starts.size() - 1 << " random, `--start-seed " << a.start_seed
      << "`); each search stops when a pass changes nothing or after " << a.passes << " passes:\n\n";
    m << "| start | its " << obj << " | search ended at | its " << obj << " | passes |\n|---|---|---|---|---|\n";
    for (const TuneStart& st : multi.starts)
      m << "| " << point_text(st.start) << " | " << num(st.start_score) << " | " << point_text(st.best) << " | "
        << num(st.best_score) << " | " << st.passes << " |\n";
    m << "\n";
  }
  m << res.trace.size() << " points evaluated (" << res.trace.size() * a.seeds << " runs) over "
    << multi.starts.size() << " start(s), " << num(wall) << " s wall.\n";
  write_file_atomic(a.out, y.str());
  write_file_atomic(md, m.str());
  std::printf("%s: %s %.4f (defaults) -> %.4f %s (tuned) after %zu points; wrote %s and %s\n",
              a.planner.c_str(), obj.c_str(), res.start_score, res.best_score, unit.c_str(), res.trace.size(), a.out.c_str(), md.c_str());
  for (const auto& [k, v] : res.best) std::printf("  %s = %s (default %s)\n", k.c_str(), num(v).c_str(), num(res.start.at(k)).c_str());
  return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand("tune", "Line-search planner parameters on mean average speed (or throughput) over seeds");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--planner", args->planner, "Planner to tune")->required();
  cmd->add_option("--params", args->params, "Comma-separated parameter keys, searched in this order")->required();
  cmd->add_option("--out", args->out, "YAML fragment to write (a planner: {NAME: ...} block)")->required();
  cmd->add_option("--markdown", args->markdown, "Markdown table to write (default: --out with .md)");
  cmd->add_option("--seeds", args->seeds, "Seeds 1..K per point (default 3)")->check(CLI::Range(1, 1000));
  cmd->add_option("--passes", args->passes, "Passes over the parameters (default 2)")->check(CLI::Range(1, 100));
  cmd->add_option("--refinements", args->refinements, "Step halvings per line search (default 3)")->check(CLI::Range(0, 20));
  cmd->add_option("--starts", args->starts,
                  "Starting points: the defaults, then K-1 random ones (log-uniform in [x/4, 4x]; default 1)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--start-seed", args->start_seed, "Seed of the random starting points (default 1)");
  cmd->add_option("--jobs,-j", args->jobs, "Parallel runs (default: number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--objective", args->objective,
                  "Run-JSON field to maximise, mean over seeds: avg_speed (cells/s, default) or throughput (missions/s)")
      ->check(CLI::IsMember({"avg_speed", "throughput"}));
  cmd->add_option("--dynamics", args->opt.dynamics, "Dynamics backend");
  cmd->add_option("--vehicles", args->opt.vehicles, "Number of vehicles");
  cmd->add_option("--duration", args->opt.duration, "Simulated time per run, s");
  cmd->add_option("--set", args->opt.sets, "Override any scenario key (repeatable)");
  cmd->add_option("--include", args->includes, "Apply a YAML fragment (e.g. an earlier tune result) first (repeatable)");
  cmd->add_flag("--quiet", args->quiet, "No per-point lines on stderr");
  cmd->callback([args, cmd, &exit_code] {
    args->argv.clear();
    args->argv.push_back(args->scenario);
    for (const auto* o : cmd->get_options()) {
      if (o->get_name() == "--help" || o->get_name() == "scenario" || o->count() == 0) continue;
      for (const auto& r : o->results()) {
        args->argv.push_back(o->get_name());
        if (o->get_expected_min() > 0) args->argv.push_back(r);
      }
    }
    exit_code = do_tune(*args);
  });
}

}  // namespace hw
