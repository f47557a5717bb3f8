#include "src/app/bench_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "physics/box2d_alone.hpp"
#include "physics/box2d_dynamics.hpp"
#include "physics/dynamics_factory.hpp"
#include "planning/planner_factory.hpp"
#include "src/app/bench_memory.hpp"
#include "src/app/run_json.hpp"
#include "src/app/setup.hpp"
#include "src/app/sweep_plot.hpp"
#include "src/app/sweep_results.hpp"
#include "src/core/cpu_clock.hpp"
#include "src/core/input_error.hpp"
#include "src/core/stats.hpp"

namespace hw {
namespace fs = std::filesystem;
namespace {

constexpr const char* kDefaultScenario =
    "grid: {size: 50, wrap: true}\nvehicles: {count: 625}\nplanner: {name: astar}\nseed: 1\nduration: 200\n";

struct BenchArgs {
  std::string planners;
  std::string dynamics;
  std::string json;
  std::string out;
  std::string scenario;
  int grid = 50;
  long vehicles = 625;
  double duration = 200;
  long long seed = 1;
  std::vector<std::string> sets;
  std::string series_grids = "20,40,60,80,100,120,160,200";
  double series_density = 0.25;
  double series_duration = 20;
  double series_warmup = 0;
  std::string series_vehicles;
  int series_vehicles_grid = 100;
  std::string series_planners;
  std::string series_dynamics;
  bool no_series = false;
  bool no_table = false;
  bool quiet = false;
  bool box2d_alone = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, ',');) {
    while (!p.empty() && p.front() == ' ') p.erase(p.begin());
    while (!p.empty() && p.back() == ' ') p.pop_back();
    if (!p.empty()) out.push_back(p);
  }
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      if (c != std::string::npos) return line.substr(c + 2);
    }
  }
  return "unknown";
}

Scenario bench_scenario(const BenchArgs& a, const std::vector<Override>& ov) {
  std::vector<Override> all;
  for (const auto& s : a.sets) all.push_back(parse_override(s));
  all.insert(all.end(), ov.begin(), ov.end());
  if (a.scenario.empty()) return parse_scenario(kDefaultScenario, "<bench default>", planner_catalog(), all);
  return load_scenario(a.scenario, planner_catalog(), all);
}

/// One measured run in this thread: sim time, wall and CPU time, peak memory; with a warm-up, also the CPU time
/// per simulated second over [warmup, end] (cpu_per_sim_s; over the whole run without one).
nlohmann::json measure(const Scenario& sc, double warmup = 0) {
  const double rss0 = rss_mib();
  const bool reset = reset_peak_rss();
  const double cpu0 = thread_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  auto sim = make_simulator(sc);
  const auto t1 = std::chrono::steady_clock::now();
  warmup = warmup > 0 && warmup < sc.duration ? warmup : 0.0;
  sim->run_until(warmup);
  const double cpu_w = thread_cpu_s();
  const long missions_w = sim->summary().missions_completed;
  sim->run_until(sc.duration);
  const auto t2 = std::chrono::steady_clock::now();
  const double cpu_end = thread_cpu_s();
  const double cpu = cpu_end - cpu0;
  const double wall = std::chrono::duration<double>(t2 - t1).count();
  const nlohmann::json rj = run_json(*sim, wall);
  nlohmann::json j;
  j["planner"] = sc.planner.name;
  j["dynamics"] = sc.dynamics;
  j["grid"] = sc.grid_size;
  j["vehicles"] = sc.vehicle_count;
  j["density"] = sc.vehicle_count / double(sc.grid_size) / sc.grid_size;
  j["sim_time_s"] = rj.at("sim_time_s");
  j["setup_s"] = std::chrono::duration<double>(t1 - t0).count();
  j["wall_time_s"] = wall;
  j["cpu_time_s"] = cpu;
  j["realtime_factor"] = wall > 0 ? rj.at("sim_time_s").get<double>() / wall : 0.0;
  j["cpu_realtime_factor"] = cpu > 0 ? rj.at("sim_time_s").get<double>() / cpu : 0.0;
  j["warmup_s"] = warmup;
  j["cpu_per_sim_s"] = (cpu_end - cpu_w) / std::max(1e-9, sc.duration - warmup);
  j["missions_after_warmup"] = rj.at("missions_completed").get<long>() - missions_w;
  j["wall_per_vehicle_second_us"] =
      1e6 * wall / std::max(1e-9, rj.at("sim_time_s").get<double>() * sc.vehicle_count);
  j["rss_before_mib"] = rss0;
  j["peak_rss_mib"] = reset ? nlohmann::json(peak_rss_mib()) : nlohmann::json(nullptr);
  j["avg_speed"] = rj.at("avg_speed");
  j["missions_completed"] = rj.at("missions_completed");
  j["plan_time_mean_us"] = rj.at("plan_time_mean_us");
  j["safety_violations"] = rj.at("safety").at("reservation_overlaps").get<long>() +
                           rj.at("safety").at("footprint_outside").get<long>() +
                           rj.at("safety").at("cannot_stop").get<long>();
  return j;
}

/// "Box2D alone" for a box2d row: a bare b2World of the same size, step and iterations (see box2d_alone.hpp),
/// timed in this thread right after the whole run; adds its CPU real-time factor and the ratio of the two.
void add_box2d_alone(const Scenario& sc, nlohmann::json& j) {
  Box2dAloneDef def;
  def.grid = sc.grid_size;
  def.boxes = sc.vehicle_count;
  def.length = sc.footprint.length;
  def.width = sc.footprint.width;
  def.dt = sc.dt;
  def.seed = static_cast<std::uint64_t>(sc.seed);
  const auto& sp = box2d_param_specs();
  for (const ParamSpec& spec : sp) {
    if (std::string(spec.key) == "velocity_iterations") def.velocity_iterations = static_cast<int>(sc.physics.get(spec));
    if (std::string(spec.key) == "position_iterations") def.position_iterations = static_cast<int>(sc.physics.get(spec));
  }
  const double sim = j.at("sim_time_s").get<double>();
  const double cpu0 = thread_cpu_s();
  const long steps = box2d_alone_run(def, sim);
  const double cpu = thread_cpu_s() - cpu0;
  const double alone = cpu > 0 ? steps * def.dt / cpu : 0.0;
  j["box2d_alone_cpu_time_s"] = cpu;
  j["box2d_alone_cpu_realtime_factor"] = alone;
  j["ratio_to_box2d_alone"] = alone > 0 ? j.at("cpu_realtime_factor").get<double>() / alone : 0.0;
}

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

void log_row(const nlohmann::json& r, bool quiet) {
  if (quiet) return;
  std::fprintf(stderr, "bench %-7s %-6s %3dx%-3d %5d vehicles: %6.1f s simulated in %7.2f s wall (%7.1fx real time, CPU %7.1fx), peak %.0f MiB\n",
               r["planner"].get<std::string>().c_str(), r["dynamics"].get<std::string>().c_str(), r["grid"].get<int>(),
               r["grid"].get<int>(), r["vehicles"].get<int>(), r["sim_time_s"].get<double>(),
               r["wall_time_s"].get<double>(), r["realtime_factor"].get<double>(), r["cpu_realtime_factor"].get<double>(),
               r["peak_rss_mib"].is_null() ? 0.0 : r["peak_rss_mib"].get<double>());
  if (r.contains("box2d_alone_cpu_realtime_factor"))
    std::fprintf(stderr, "bench   Box2D alone: CPU %7.1fx real time; whole run / alone = %.3f\n",
                 r["box2d_alone_cpu_realtime_factor"].get<double>(), r["ratio_to_box2d_alone"].get<double>());
}

/// Legend name of a series run: planner (with the backend when several), and which series.
std::string line_name(const nlohmann::json& r, bool with_dynamics) {
  std::string name = r["planner"].get<std::string>();
  if (with_dynamics) name += " " + r["dynamics"].get<std::string>();
  const std::string kind = r.value("series", "grid");
  return name + (kind == "fleet" ? " (fixed grid " + std::to_string(r["grid"].get<int>()) + ")" : " (fixed density)");
}

}  // namespace

nlohmann::json scaling_fits(const nlohmann::json& series) {
  std::map<std::string, std::vector<std::pair<double, double>>> pts;
  std::map<std::string, nlohmann::json> meta;
  for (const auto& r : series) {
    const std::string key = r["planner"].get<std::string>() + "|" + r["dynamics"].get<std::string>() + "|" +
                            r.value("series", std::string("grid"));
    pts[key].push_back({r["vehicles"].get<double>(), r["cpu_per_sim_s"].get<double>()});
    meta[key] = {{"planner", r["planner"]}, {"dynamics", r["dynamics"]}, {"series", r.value("series", std::string("grid"))},
                 {"warmup_s", r.value("warmup_s", 0.0)}, {"sim_time_s", r["sim_time_s"]}};
    if (r.value("series", std::string("grid")) == "fleet") meta[key]["grid"] = r["grid"];
    else meta[key]["density"] = r["density"];
  }
  nlohmann::json fits = nlohmann::json::array();
  for (const auto& [key, p] : pts) {
    std::vector<double> x, y;
    for (const auto& [a, b] : p) {
      if (a > 0 && b > 0) {
        x.push_back(a);
        y.push_back(b);
      }
    }
    nlohmann::json f = meta[key];
    f["points"] = x.size();
    if (x.size() >= 2 && x.front() != x.back()) {
      const LineFit lf = loglog_fit(x, y);
      f["exponent"] = lf.slope;
      f["exponent_se"] = std::isnan(lf.slope_se) ? nlohmann::json(nullptr) : nlohmann::json(lf.slope_se);
      f["exponent_ci95"] = std::isnan(lf.slope_half) ? nlohmann::json(nullptr) : nlohmann::json(lf.slope_half);
      f["r2"] = lf.r2;
    }
    fits.push_back(f);
  }
  return fits;
}

std::string scaling_md(const nlohmann::json& fits) {
  std::ostringstream m;
  m << "| planner | dynamics | series | points | warm-up s | simulated s | exponent of CPU/sim-s in vehicles | 95 % CI | R² |\n";
  m << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : fits) {
    const std::string series = f["series"].get<std::string>() == "fleet"
                                   ? "fixed grid " + std::to_string(f["grid"].get<int>()) + "x" + std::to_string(f["grid"].get<int>())
                                   : "fixed density " + fixed(f["density"].get<double>(), 2);
    m << "| " << f["planner"].get<std::string>() << " | " << f["dynamics"].get<std::string>() << " | " << series << " | "
      << f["points"].get<int>() << " | " << fixed(f["warmup_s"].get<double>(), 0) << " | "
      << fixed(f["sim_time_s"].get<double>(), 0) << " | ";
    if (f.contains("exponent")) {
      m << "**" << fixed(f["exponent"].get<double>(), 3) << "** | ";
      m << (f["exponent_ci95"].is_null() ? std::string("–") : "± " + fixed(f["exponent_ci95"].get<double>(), 3)) << " | "
        << fixed(f["r2"].get<double>(), 4) << " |\n";
    } else {
      m << "– | – | – |\n";
    }
  }
  return m.str();
}

namespace {

int do_bench(const BenchArgs& a) {
  std::vector<std::string> planners = split(a.planners), dyns = split(a.dynamics);
  if (planners.empty()) planners = planner_names();
  if (dyns.empty()) dyns = dynamics_names();
  std::vector<std::string> splanners = a.series_planners.empty() ? planners : split(a.series_planners);
  std::vector<std::string> sdyns = a.series_dynamics.empty() ? std::vector<std::string>{dyns.front()} : split(a.series_dynamics);
  std::vector<int> grids;
  for (const auto& g : split(a.series_grids)) {
    try {
      grids.push_back(std::stoi(g));
    } catch (const std::exception&) {
      throw InputError("--series-grids", 0, 0, "not a grid size: '" + g + "'");
    }
  }
  std::vector<long> fleets;
  for (const auto& g : split(a.series_vehicles)) {
    try {
      fleets.push_back(std::stol(g));
    } catch (const std::exception&) {
      throw InputError("--series-vehicles", 0, 0, "not a number of vehicles: '" + g + "'");
    }
    const long cells = static_cast<long>(a.series_vehicles_grid) * a.series_vehicles_grid;
    if (fleets.back() < 1 || fleets.back() > cells)
      throw InputError("--series-vehicles", 0, 0, "needs 1.." + std::to_string(cells) + " vehicles, got " + g);
  }
  if (!(a.series_warmup >= 0 && a.series_warmup < a.series_duration))
    throw InputError("--series-warmup", 0, 0, "must be at least 0 and below --series-duration");
  // Validate every combination before measuring anything.
  auto table_ov = [&](const std::string& p, const std::string& d) {
    return std::vector<Override>{{"planner.name", p}, {"dynamics", d}, {"grid.size", std::to_string(a.grid)},
                                 {"vehicles.count", std::to_string(a.vehicles)}, {"duration", fixed(a.duration, 6)},
                                 {"seed", std::to_string(a.seed)}};
  };
  auto series_ov = [&](const std::string& p, const std::string& d, int L) {
    const long n = std::max(1L, std::lround(a.series_density * L * L));
    return std::vector<Override>{{"planner.name", p}, {"dynamics", d}, {"grid.size", std::to_string(L)},
                                 {"vehicles.count", std::to_string(n)}, {"duration", fixed(a.series_duration, 6)},
                                 {"seed", std::to_string(a.seed)}};
  };
  auto fleet_ov = [&](const std::string& p, const std::string& d, long n) {
    return std::vector<Override>{{"planner.name", p}, {"dynamics", d}, {"grid.size", std::to_string(a.series_vehicles_grid)},
                                 {"vehicles.count", std::to_string(n)}, {"duration", fixed(a.series_duration, 6)},
                                 {"seed", std::to_string(a.seed)}};
  };
  if (!a.no_table)
    for (const auto& p : planners)
      for (const auto& d : dyns) (void)make_simulator(bench_scenario(a, table_ov(p, d)));
  if (!a.no_series)
    for (const auto& p : splanners)
      for (const auto& d : sdyns) {
        (void)bench_scenario(a, series_ov(p, d, grids.empty() ? 20 : grids.front()));
        if (!fleets.empty()) (void)bench_scenario(a, fleet_ov(p, d, fleets.front()));
      }
  std::string json_path = a.json, csv_path, png_path, md_path, scaling_path;
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) throw InputError("--out", 0, 0, "cannot create '" + a.out + "': " + ec.message());
    if (json_path.empty()) json_path = (fs::path(a.out) / "bench.json").string();
    csv_path = (fs::path(a.out) / "bench_series.csv").string();
    png_path = (fs::path(a.out) / "bench_scaling.png").string();
    md_path = (fs::path(a.out) / "table2.md").string();
    scaling_path = (fs::path(a.out) / "scaling.md").string();
  }
  if (!json_path.empty()) check_writable(json_path, "--json");

  nlohmann::json out;
  out["machine"] = {{"cpu", cpu_model()}, {"cores", std::thread::hardware_concurrency()}};
  out["table2"] = nlohmann::json::array();
  out["series"] = nlohmann::json::array();
  if (!a.no_table) {
    for (const auto& p : planners) {
      for (const auto& d : dyns) {
        const Scenario sc = bench_scenario(a, table_ov(p, d));
        nlohmann::json r = measure(sc);
        if (a.box2d_alone && d == "box2d") add_box2d_alone(sc, r);
        log_row(r, a.quiet);
        out["table2"].push_back(r);
      }
    }
  }
  if (!a.no_series) {
    for (const auto& p : splanners) {
      for (const auto& d : sdyns) {
        for (int L : grids) {
          nlohmann::json r = measure(bench_scenario(a, series_ov(p, d, L)), a.series_warmup);
          r["series"] = "grid";
          log_row(r, a.quiet);
          out["series"].push_back(r);
        }
        for (long n : fleets) {
          nlohmann::json r = measure(bench_scenario(a, fleet_ov(p, d, n)), a.series_warmup);
          r["series"] = "fleet";
          log_row(r, a.quiet);
          out["series"].push_back(r);
        }
      }
    }
  }
  out["fits"] = scaling_fits(out["series"]);
  // Outputs.
  if (!json_path.empty()) write_file_atomic(json_path, out.dump(2) + "\n");
  std::ostringstream md;
  md << "| planner | dynamics | grid | vehicles | simulated s | wall s | sim/wall | sim/CPU | peak RSS MiB | avg_speed |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : out["table2"]) {
    md << "| " << r["planner"].get<std::string>() << " | " << r["dynamics"].get<std::string>() << " | "
       << r["grid"].get<int>() << "x" << r["grid"].get<int>() << " | " << r["vehicles"].get<int>() << " | "
       << fixed(r["sim_time_s"].get<double>(), 0) << " | " << fixed(r["wall_time_s"].get<double>(), 2) << " | **"
       << fixed(r["realtime_factor"].get<double>(), 1) << "** | " << fixed(r["cpu_realtime_factor"].get<double>(), 1)
       << " | " << (r["peak_rss_mib"].is_null() ? std::string("?") : fixed(r["peak_rss_mib"].get<double>(), 0)) << " | "
       << fixed(r["avg_speed"].get<double>(), 3) << " |\n";
  }
  if (!md_path.empty()) write_file_atomic(md_path, md.str());
  if (!out["table2"].empty()) std::printf("%s", md.str().c_str());
  if (!md_path.empty() && !out["fits"].empty()) write_file_atomic(scaling_path, scaling_md(out["fits"]));
  if (!out["fits"].empty()) std::printf("%s", scaling_md(out["fits"]).c_str());
  if (!csv_path.empty() && !out["series"].empty()) {
    std::vector<RunRecord> recs;
    int id = 0;
    for (const auto& r : out["series"]) recs.push_back({++id, {}, r, ""});
    Table t = results_table({}, recs);
    write_file_atomic(csv_path, csv_text(t));
    PlotDef def;
    def.title = "highways bench: CPU per simulated second (grid series at density " + fixed(a.series_density, 2) +
                "; fleet series on " + std::to_string(a.series_vehicles_grid) + "x" +
                std::to_string(a.series_vehicles_grid) + "), " + fixed(a.series_duration, 0) + " s simulated" +
                (a.series_warmup > 0 ? ", measured after " + fixed(a.series_warmup, 0) + " s warm-up" : "");
    def.xlabel = "vehicles";
    def.ylabel = "CPU time per simulated second, s";
    def.logx = def.logy = true;
    std::map<std::string, std::size_t> line_of;
    for (const auto& r : out["series"]) {
      const std::string name = line_name(r, sdyns.size() > 1);
      if (!line_of.count(name)) {
        line_of[name] = def.lines.size();
        def.lines.push_back({name, {}, {}, {}, {}});
      }
      PlotLine& l = def.lines[line_of[name]];
      l.x.push_back(r["vehicles"].get<double>());
      l.y.push_back(r["cpu_per_sim_s"].get<double>());
    }
    std::string err;
    if (!write_plot_png(def, png_path, err)) std::cerr << "highways: warning: no plot " << png_path << ": " << err << "\n";
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Table 2 analogue: simulated/wall time per planner and backend; scaling series");
  cmd->add_option("--planners", a->planners, "Comma-separated planners (default: all)");
  cmd->add_option("--dynamics", a->dynamics, "Comma-separated backends (default: all)");
  cmd->add_option("--json", a->json, "Write all measurements as JSON to FILE");
  cmd->add_option("--out", a->out, "Directory for bench.json, table2.md, bench_series.csv, bench_scaling.png");
  cmd->add_option("--scenario", a->scenario, "Base scenario (default: built-in 50x50 torus; planner blocks are used)");
  cmd->add_option("--grid", a->grid, "Table: grid size L (default 50)")->check(CLI::Range(2, 4096));
  cmd->add_option("--vehicles", a->vehicles, "Table: vehicles (default 625)")->check(CLI::Range(1L, 100000000L));
  cmd->add_option("--duration", a->duration, "Table: simulated time, s (default 200)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "Random seed (default 1)");
  cmd->add_option("--set", a->sets, "Override any scenario key (repeatable)");
  cmd->add_option("--series-grids", a->series_grids, "Series: grid sizes (default 20,40,60,80,100,120,160,200)");
  cmd->add_option("--series-density", a->series_density, "Series: vehicles per cell (default 0.25)")->check(CLI::Range(1e-6, 1.0));
  cmd->add_option("--series-duration", a->series_duration, "Series: simulated time per run, s (default 20)")->check(CLI::PositiveNumber);
  cmd->add_option("--series-warmup", a->series_warmup, "Series: CPU per simulated second is measured after this, s (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--series-vehicles", a->series_vehicles, "Series: also these fleet sizes on a fixed grid (e.g. 500,1000,2000)");
  cmd->add_option("--series-vehicles-grid", a->series_vehicles_grid, "Series: the fixed grid of --series-vehicles (default 100)")
      ->check(CLI::Range(2, 4096));
  cmd->add_option("--series-planners", a->series_planners, "Series: planners (default: --planners)");
  cmd->add_option("--series-dynamics", a->series_dynamics, "Series: backends (default: the first of --dynamics)");
  cmd->add_flag("--no-series", a->no_series, "Skip the scaling series");
  cmd->add_flag("--no-table", a->no_table, "Skip the Table 2 runs");
  cmd->add_flag("--quiet", a->quiet, "No per-run lines on stderr");
  cmd->add_flag("--box2d-alone", a->box2d_alone,
                "Table box2d rows: also time a bare b2World of the same size (Box2D alone) and report the CPU ratio");
  cmd->callback([a, &exit_code] { exit_code = do_bench(*a); });
}

}  // namespace hw
