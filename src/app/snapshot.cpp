#include "src/app/snapshot.hpp"

#include "render/png_writer.hpp"
#include "render/renderer.hpp"
#include "src/app/run_json.hpp"
#include "src/app/scene_builder.hpp"
#include "src/core/input_error.hpp"

namespace hw {

void check_snapshot(const std::string& path, double at, double duration) {
  if (path.size() < 4 || path.substr(path.size() - 4) != ".png")
    throw InputError("--snapshot", 0, 0, "'" + path + "' must end in .png");
  if (at > duration)
    throw InputError("--at", 0, 0, "snapshot time " + std::to_string(at) + " s is after the end of the run (" +
                                       std::to_string(duration) + " s)");
  check_writable(path, "--snapshot");
}

double snapshot_time(double at, double duration) { return at < 0 ? duration : at; }

void write_snapshot(const Simulator& sim, const std::string& path, int size) {
  Renderer r(size, size);
  write_png(path, r.draw(build_scene(sim)));
}

}  // namespace hw
