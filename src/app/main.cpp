// highways: simulator and planners for fleets of warehouse robots on a grid.
#include <CLI/CLI.hpp>
#include <iostream>

#include "src/app/commands.hpp"
#include "src/core/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"highways: adaptive-highways planners and simulator for fleets of grid robots"};
  app.require_subcommand(1);
  int exit_code = 0;
  hw::add_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const hw::InputError& e) {
    std::cerr << "highways: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "highways: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
