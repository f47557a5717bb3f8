#include "src/app/commands.hpp"

#include "src/app/render_command.hpp"
#include "src/app/run_command.hpp"
#include "src/app/track_command.hpp"
#include "src/app/sweep_command.hpp"
#include "src/app/tune_command.hpp"
#include "src/app/bench_command.hpp"
#include "src/app/compare_command.hpp"

namespace hw {

void add_commands(CLI::App& app, int& exit_code) {
  add_run_command(app, exit_code);
  add_track_command(app, exit_code);
  add_render_command(app, exit_code);
  add_sweep_command(app, exit_code);
  add_tune_command(app, exit_code);
  add_bench_command(app, exit_code);
  add_compare_command(app, exit_code);
}

}  // namespace hw
