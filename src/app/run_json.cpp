#include "src/app/run_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "src/core/input_error.hpp"

namespace hw {

nlohmann::json run_json(const Simulator& sim, double wall_time_s) {
  const Scenario& sc = sim.scenario();
  const RunSummary s = sim.summary();
  nlohmann::json j;
  j["scenario"] = sc.file;
  j["planner"] = sc.planner.name;
  j["dynamics"] = sc.dynamics;
  const Grid& grid = sim.grid();
  j["grid"] = {{"size", sc.grid_size}, {"width", grid.width()}, {"height", grid.height()}, {"wrap", sc.wrap},
               {"free_cells", grid.free_cells()}};
  if (!sc.map_source.empty()) j["grid"]["map"] = sc.map_source;
  j["vehicles"] = sc.vehicle_count;
  j["density"] = static_cast<double>(sc.vehicle_count) / grid.free_cells();  // vehicles per free cell
  j["seed"] = sc.seed;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = wall_time_s;
  j["realtime_factor"] = wall_time_s > 0 ? s.sim_time_s / wall_time_s : 0.0;
  j["physics_engine_s"] = sim.dynamics().engine_time_s();  // wall time inside b2World::Step (box2d), s
  j["avg_speed"] = s.avg_speed;
  j["missions_completed"] = s.missions_completed;
  j["throughput"] = s.throughput;
  j["plans"] = s.plans;
  j["failed_plans"] = s.failed_plans;
  j["planner_calls"] = s.planner_calls;
  j["plan_time_mean_us"] = s.plan_time_mean_us;
  j["plan_time_max_us"] = s.plan_time_max_us;
  j["faults_injected"] = s.faults_injected;
  nlohmann::json stalls = nlohmann::json::array();
  for (const StallEvent& e : sim.world().stalls) {
    nlohmann::json cells = nlohmann::json::array();
    for (const Cell& c : e.cells) cells.push_back({c.i, c.j});
    stalls.push_back({{"detected_s", e.detected_s},
                      {"cleared_s", e.cleared_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(e.cleared_s)},
                      {"vehicles", e.vehicles},
                      {"cells", cells}});
  }
  j["stalls"] = stalls;
  nlohmann::json timeline = nlohmann::json::array();
  for (const TimelinePoint& p : sim.world().timeline) {
    timeline.push_back({{"t", p.t}, {"missions", p.missions}, {"distance", p.distance}, {"active", p.active},
                        {"violations", p.violations}});
  }
  j["timeline"] = timeline;
  j["stalls_open"] = s.stalls_open;
  j["stalls_open_standing"] = s.stalls_open_standing;
  j["no_progress_max_s"] = s.no_progress_max_s;
  j["no_progress_max_vehicle"] = s.no_progress_max_vehicle;
  j["no_progress_max_at_s"] = s.no_progress_max_at_s;
  j["mission_time_max_s"] = s.mission_time_max_s;
  j["mission_time_max_vehicle"] = s.mission_time_max_vehicle;
  j["mission_time_max_at_s"] = s.mission_time_max_at_s;
  j["safety"] = {{"reservation_overlaps", s.safety.reservation_overlaps},
                 {"footprint_outside", s.safety.footprint_outside},
                 {"cannot_stop", s.safety.cannot_stop},
                 {"obstacle_contacts", s.safety.obstacle_contacts},
                 {"vehicle_contacts", s.safety.vehicle_contacts},
                 {"min_margin_cells", std::isnan(s.min_margin_cells) ? nlohmann::json(nullptr)
                                                                     : nlohmann::json(s.min_margin_cells)}};
  return j;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

void check_writable(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(flag, 0, 0, "'" + path + "' is a directory, expected a file");
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) throw InputError(flag, 0, 0, "directory '" + parent.string() + "' does not exist");
  const std::string probe = path + ".probe";
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw InputError(flag, 0, 0, "cannot write '" + path + "'");
  std::fclose(f);
  std::remove(probe.c_str());
}

}  // namespace hw
