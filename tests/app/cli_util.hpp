#pragma once
// Runs the highways executable from tests and captures exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hw::test {

/// Result of one command.
struct CmdResult {
  int code = -1;     ///< exit code
  std::string out;   ///< stdout
  std::string err;   ///< stderr
};

/// A fresh empty temporary directory for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("highways_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

/// Reads a whole file ("" if missing).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `ENV highways ARGS` (ENV: shell variable assignments such as "LD_DEBUG=files", may be empty; ARGS a
/// shell-quoted argument string) with stdin from /dev/null.
inline CmdResult highways_env(const std::string& env, const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const auto out = dir / ("hw_out_" + tag), err = dir / ("hw_err_" + tag);
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(HIGHWAYS_BINARY) + " " + args + " </dev/null >" + out.string() + " 2>" + err.string();
  const int st = std::system(cmd.c_str());
  CmdResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// Runs `highways ARGS` (a shell-quoted argument string) with stdin from /dev/null.
inline CmdResult highways(const std::string& args) { return highways_env("", args); }

/// Writes text to a file.
inline void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// The plain planner's head-on lock (tests/sim/stall_detector_test.cpp), 40 s: one stall event, detected in the
/// first half of the run and open and standing at the end.
inline constexpr const char* kHeadOnLock =
    "grid: {size: 20}\ndynamics: ideal\nvehicles:\n  list:\n"
    "    - {start: [2, 5], heading: H, targets: [[9, 5]]}\n"
    "    - {start: [9, 5], heading: H, targets: [[2, 5]]}\n"
    "planner: {name: astar, replan_after: 2}\nmonitor: {stall_after: 10}\nduration: 40\n";

}  // namespace hw::test
