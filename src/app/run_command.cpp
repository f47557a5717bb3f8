#include "src/app/run_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "src/app/progress.hpp"
#include "src/app/run_json.hpp"
#include "src/app/setup.hpp"
#include "src/app/snapshot.hpp"
#include "src/app/lifelong_view.hpp"
#include "src/app/mission_log.hpp"
#include "src/app/steady_window.hpp"
#include "src/core/cpu_clock.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

struct RunArgs {
  std::string scenario;
  RunOptions opt;
  std::string json;
  bool strict = false;
  bool quiet = false;
  std::string snapshot;  // --snapshot FILE.png
  double at = -1;        // --at S (-1: the end of the run)
  int threads = 1;       // --threads N
  std::string missions;  // --missions FILE.csv
};

int do_run(const RunArgs& a) {
  Scenario sc = load_with_options(a.scenario, a.opt);
  const std::string json_path = a.json.empty() ? sc.json_out : a.json;
  if (!json_path.empty()) check_writable(json_path, "--json");
  if (!a.missions.empty()) check_writable(a.missions, "--missions");
  if (!a.snapshot.empty()) check_snapshot(a.snapshot, a.at, sc.duration);
  auto sim = make_simulator(sc);
  sim->set_strict(a.strict);
  sim->set_threads(a.threads);
  // CPU time of every thread of the process when there are workers (else of this thread, as before).
  const auto cpu_now = [&a] { return a.threads > 1 ? process_cpu_s() : thread_cpu_s(); };
  Progress progress("run " + sc.planner.name, sc.duration, "s simulated", !a.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_now();
  const auto tick = [&](const Simulator& s) { progress.update(s.world().time); };
  // The fleet's totals at the end of `warmup` (averages cover [warmup, end]) and at half time (throughput_window).
  MarkedRun marked(*sim, sc.warmup, sc.duration, [&] { return cpu_now() - cpu0; });
  // With --missions the run is stepped one physics step at a time so the log sees every step (the same steps).
  std::unique_ptr<MissionLog> log = a.missions.empty() ? nullptr : std::make_unique<MissionLog>(*sim);
  const auto run_to = [&](double t) {
    if (!log) return marked.run_to(t, tick);
    for (long k = sim->world().step + 1; k <= std::lround(t / sc.dt); ++k) {
      marked.run_to(static_cast<double>(k) * sc.dt, tick);
      log->observe(*sim);
    }
  };
  try {
    if (!a.snapshot.empty()) {
      run_to(snapshot_time(a.at, sc.duration));
      write_snapshot(*sim, a.snapshot);
    }
    run_to(sc.duration);
  } catch (const SafetyAbort& e) {
    progress.finish();
    std::cerr << "highways: strict: " << e.what() << "\n";
    return 3;
  }
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j = run_json(*sim, wall);
  add_lifelong_view(j, *sim, marked.half());
  const double cpu = cpu_now() - cpu0;
  j["cpu_time_s"] = cpu;  // the run's CPU: the loop thread's (every thread's with --threads > 1), s
  j["cpu_realtime_factor"] = cpu > 0 ? sc.duration / cpu : 0.0;  // simulated s per CPU s of the run
  j["process_cpu_time_s"] = process_cpu_s();  // the whole process from its start (loading, set-up, run), s
  if (sc.warmup > 0) {
    j["cpu_per_sim_s"] = sc.duration > 0 ? cpu / sc.duration : 0.0;
    apply_window(j, *sim, marked.warm(), cpu);
  }
  const RunSummary s = sim->summary();
  std::printf("%s: %d vehicles on %dx%d %s, planner %s, dynamics %s, %.0f s simulated in %.2f s wall (%.0fx real time)\n",
              sc.file.c_str(), sc.vehicle_count, sc.grid_size, sc.grid_height > 0 ? sc.grid_height : sc.grid_size, sc.wrap ? "torus" : "bounded grid",
              sc.planner.name.c_str(), sc.dynamics.c_str(), s.sim_time_s, wall, wall > 0 ? s.sim_time_s / wall : 0.0);
  std::printf("  average speed %.3f cells/s, %ld missions (%.3f per s), safety violations %ld\n", s.avg_speed,
              s.missions_completed, s.throughput, s.safety.total());
  if (sc.warmup > 0)
    std::printf("  after the %.0f s warm-up: average speed %.3f cells/s, %ld missions (%.3f per s)\n", sc.warmup,
                j["avg_speed"].get<double>(), j["missions_completed"].get<long>(), j["throughput"].get<double>());
  if (s.stall_events > 0) {
    int shown = 0;
    for (const StallEvent& e : sim->world().stalls) {
      if (shown++ == 3) break;
      std::fprintf(stderr, "highways: warning: %zu vehicle(s) made no progress for %.0f s from t=%.1f s (vehicles",
                   e.vehicles.size(), sc.monitor.stall_after, e.detected_s - sc.monitor.stall_after);
      for (std::size_t k = 0; k < e.vehicles.size() && k < 8; ++k) {
        std::fprintf(stderr, " %d@[%d,%d]", e.vehicles[k], e.cells[k].i, e.cells[k].j);
      }
      std::fprintf(stderr, "%s)%s\n", e.vehicles.size() > 8 ? " ..." : "",
                   e.cleared_s < 0 ? ", still stalled at the end" : "");
    }
    std::fprintf(stderr,
                 "highways: warning: %ld stall event(s) in all, %ld still open at the end (JSON 'stalls'), %ld of them "
                 "standing where they last got closer; the longest wait without progress: %.0f s, vehicle %d, until "
                 "t=%.0f s; the longest mission: %.0f s, vehicle %d, until t=%.0f s\n",
                 s.stall_events, s.stalls_open, s.stalls_open_standing, s.no_progress_max_s,
                 s.no_progress_max_vehicle, s.no_progress_max_at_s, s.mission_time_max_s, s.mission_time_max_vehicle,
                 s.mission_time_max_at_s);
  }
  if (!json_path.empty()) write_file_atomic(json_path, j.dump(2) + "\n");
  if (log) write_file_atomic(a.missions, log->csv());
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate one scenario and report speed, missions and safety");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  add_scenario_options(cmd, args->opt);
  cmd->add_option("--json", args->json, "Write the run JSON to FILE");
  cmd->add_option("--missions", args->missions,
                  "Write one CSV row per completed mission to FILE: free-flow time, distance, time moving, turning "
                  "and standing (diagnostic; the run is unchanged)");
  cmd->add_flag("--strict", args->strict, "Abort at the first safety violation (exit 3)");
  cmd->add_flag("--quiet", args->quiet, "No progress line");
  cmd->add_option("--snapshot", args->snapshot, "Write the platform view at --at to FILE.png (1024x1024)");
  cmd->add_option("--at", args->at, "Snapshot time, s (default: the end of the run)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args->threads,
                  "Threads for the per-vehicle work of each step (controllers, ideal dynamics, safety monitor); "
                  "results are identical for any N (default 1)")
      ->check(CLI::Range(1, 64));
  cmd->callback([args, &exit_code] { exit_code = do_run(*args); });
}

}  // namespace hw
