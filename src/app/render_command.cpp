#include "src/app/render_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "render/png_writer.hpp"
#include "render/renderer.hpp"
#include "render/video_writer.hpp"
#include "src/app/highway_map.hpp"
#include "src/app/progress.hpp"
#include "src/app/run_json.hpp"
#include "src/app/scene_builder.hpp"
#include "src/app/setup.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RenderArgs {
  std::string scenario;
  RunOptions opt;
  std::string out;
  double fps = 30;
  double speed = 1;
  int size = 1024;
  double from = 0;
  double to = -1;
  std::string highways;
  double window = -1;
  std::string series;
  bool quiet = false;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Checks that `dir` is (or can be created as) a writable directory.
void check_dir(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(flag, 0, 0, "'" + dir + "' exists and is not a directory");
  fs::path p = fs::path(dir);
  if (!fs::exists(p, ec)) {
    fs::path parent = p.parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec))
      throw InputError(flag, 0, 0, "directory '" + parent.string() + "' does not exist");
    check_writable((parent / ".highways_probe").string(), flag);
  } else {
    check_writable((p / ".highways_probe").string(), flag);
  }
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int do_render(const RenderArgs& a) {
  if (a.size <= 0 || a.size % 2 != 0 || a.size < kMinRenderSize || a.size > kMaxRenderSize)
    throw InputError("--size", 0, 0,
                     "frame size " + std::to_string(a.size) + " must be even and between " +
                         std::to_string(kMinRenderSize) + " and " + std::to_string(kMaxRenderSize) + " pixels");
  if (!(a.fps > 0 && a.fps <= 240)) throw InputError("--fps", 0, 0, "frames per second must be in (0, 240]");
  if (!(a.speed > 0)) throw InputError("--speed", 0, 0, "speed must be > 0");
  if (!(a.from >= 0)) throw InputError("--from", 0, 0, "start time must be >= 0 s");
  if (a.out.empty() && a.highways.empty() && a.series.empty())
    throw InputError("render", 0, 0, "nothing to write: give --out, --highways or --highways-series");
  Scenario sc = load_with_options(a.scenario, a.opt);
  const double to = a.to >= 0 ? a.to : sc.duration;
  if (!(to > a.from)) throw InputError("--to", 0, 0, "end time must be after --from");
  if (a.window == 0 || (a.window < 0 && a.window != -1)) throw InputError("--window", 0, 0, "window must be > 0 s");
  const double window = a.window > 0 ? a.window : to - a.from;
  if (!a.series.empty() && window > to - a.from + 1e-9)
    throw InputError("--window", 0, 0, "window is longer than --from..--to: no map to write");

  const bool video = !a.out.empty() && ends_with(a.out, ".mp4");
  if (video) {
    check_writable(a.out, "--out");
    if (find_on_path("ffmpeg").empty())
      throw InputError("--out", 0, 0, "ffmpeg not found on PATH: install the Debian package ffmpeg to write MP4 "
                                      "(or give a directory for PNG frames)");
  } else if (!a.out.empty()) {
    check_dir(a.out, "--out");
  }
  if (!a.highways.empty()) {
    if (!ends_with(a.highways, ".png")) throw InputError("--highways", 0, 0, "'" + a.highways + "' must end in .png");
    check_writable(a.highways, "--highways");
  }
  if (!a.series.empty()) check_dir(a.series, "--highways-series");

  auto sim = make_simulator(sc);
  const double dt = sc.dt;
  const double interval = a.speed / a.fps;
  const long frames = a.out.empty() ? 0 : static_cast<long>(std::floor((to - a.from) / interval + 1e-6));
  const double map_from = std::max(a.from, to - window);  // the single --highways map covers [map_from, to]
  const long windows = a.series.empty() ? 0 : static_cast<long>(std::floor((to - a.from) / window + 1e-6));

  std::vector<std::string> written;  // files to remove if anything fails
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<FrameSink> sink;
  auto get_renderer = [&]() -> Renderer& {
    if (!renderer) renderer = std::make_unique<Renderer>(a.size, a.size);
    return *renderer;
  };
  const Grid& grid = sim->grid();
  HighwayMap map(grid.width(), grid.height()), series_map(grid.width(), grid.height());
  long window_index = 0;
  double t_sim = 0, t_build = 0, t_draw = 0, t_push = 0;
  const auto t0 = Clock::now();
  Progress progress("render", to, "s simulated", !a.quiet);

  auto map_header = [&](double t_a, double t_b) {
    char line[256];
    std::snprintf(line, sizeof line, "highway map  t = %.1f-%.1f s   planner %s   %d vehicles on %dx%d", t_a, t_b,
                  sc.planner.name.c_str(), sc.vehicle_count, grid.width(), grid.height());
    return std::vector<std::string>{line};
  };
  auto advance_to = [&](double t) {
    const auto s0 = Clock::now();
    while (sim->world().time < t - 1e-9) {
      sim->step();
      const double now = sim->world().time;
      if (now > a.from + 1e-9) {
        if (!a.highways.empty() && now > map_from + 1e-9) map.sample(*sim, dt);
        if (window_index < windows) {
          series_map.sample(*sim, dt);
          const double end = a.from + (window_index + 1) * window;
          if (now >= end - 1e-9) {
            char name[32];
            std::snprintf(name, sizeof name, "highways_%03ld.png", window_index);
            const std::string path = (fs::path(a.series) / name).string();
            write_png(path, get_renderer().draw(series_map.view(sc.wrap, map_header(end - window, end))));
            written.push_back(path);
            series_map.clear();
            ++window_index;
          }
        }
      }
      if (sim->world().step % 200 == 0) progress.update(now);
    }
    t_sim += seconds_since(s0);
  };

  try {
    if (!a.series.empty()) {
      std::error_code ec;
      fs::create_directories(a.series, ec);
      if (ec) throw InputError("--highways-series", 0, 0, "cannot create directory '" + a.series + "': " + ec.message());
    }
    if (!a.out.empty()) {
      if (video) {
        sink = std::make_unique<VideoWriter>(a.out, a.size, a.size, a.fps);
      } else {
        std::error_code ec;
        fs::create_directories(a.out, ec);
        if (ec) throw InputError("--out", 0, 0, "cannot create directory '" + a.out + "': " + ec.message());
        sink = std::make_unique<PngDirectoryWriter>(a.out, 2);
      }
    }
    for (long k = 0; k < frames; ++k) {
      advance_to(a.from + k * interval);
      auto s0 = Clock::now();
      const SceneView view = build_scene(*sim);
      t_build += seconds_since(s0);
      s0 = Clock::now();
      const Image& img = get_renderer().draw(view);
      t_draw += seconds_since(s0);
      s0 = Clock::now();
      sink->push(img);
      t_push += seconds_since(s0);
    }
    advance_to(to);
    const auto s0 = Clock::now();
    if (sink) sink->finish();
    t_push += seconds_since(s0);
    if (!a.highways.empty()) {
      write_png(a.highways, get_renderer().draw(map.view(sc.wrap, map_header(map_from, to))));
      written.push_back(a.highways);
    }
  } catch (...) {
    progress.finish();
    if (sink) sink->discard();
    for (const std::string& p : written) std::remove(p.c_str());
    throw;
  }
  progress.finish();
  const double wall = seconds_since(t0);
  if (!a.out.empty())
    std::printf("%s: %ld frames %dx%d, t = %.2f..%.2f s, in %.2f s wall = %.1f frames/s "
                "(simulate %.2f s, build %.2f s, draw %.2f s, write/encode wait %.2f s)\n",
                a.out.c_str(), frames, a.size, a.size, a.from, to, wall, wall > 0 ? frames / wall : 0.0, t_sim, t_build,
                t_draw, t_push);
  if (!a.highways.empty())
    std::printf("%s: highway map of t = %.1f..%.1f s, one-wayness %.3f\n", a.highways.c_str(), map_from, to,
                map.one_wayness());
  if (!a.series.empty())
    std::printf("%s: %ld highway maps (highways_000.png ...) of %.1f s each\n", a.series.c_str(), windows, window);
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scenario: MP4 video or PNG frames, and emergent-highway maps");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", args->out, "FILE.mp4 (video via ffmpeg) or DIR (PNG frames frame_00000.png, ...)");
  cmd->add_option("--fps", args->fps, "Frames per second of the video")->capture_default_str();
  cmd->add_option("--speed", args->speed, "Simulated seconds per second of video")->capture_default_str();
  cmd->add_option("--size", args->size, "Frame width = height, pixels (even)")->capture_default_str();
  cmd->add_option("--from", args->from, "First frame at this simulated time, s")->capture_default_str();
  cmd->add_option("--to", args->to, "Stop at this simulated time, s (default: the scenario's duration)");
  cmd->add_option("--highways", args->highways, "Write the highway map of the last --window seconds to FILE.png");
  cmd->add_option("--window", args->window, "Highway-map window, s (default: all of --from..--to)");
  cmd->add_option("--highways-series", args->series, "Write one highway map per --window to DIR/highways_NNN.png");
  add_scenario_options(cmd, args->opt, /*with_duration=*/false);  // --from/--to bound a render
  cmd->add_flag("--quiet", args->quiet, "No progress line");
  cmd->callback([args, &exit_code] { exit_code = do_render(*args); });
}

}  // namespace hw
