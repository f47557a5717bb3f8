#include "src/app/commands.hpp"

#include "src/app/run_command.hpp"
#include "src/app/track_command.hpp"

namespace hw {

void add_commands(CLI::App& app, int& exit_code) {
  add_run_command(app, exit_code);
  add_track_command(app, exit_code);
}

}  // namespace hw
