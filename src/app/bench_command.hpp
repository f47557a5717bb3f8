#pragma once
/// \file `highways bench`: the Table 2 analogue (simulated time / wall time per planner and backend on one
/// scenario, peak memory, all in one process) and scaling series (grid sizes at fixed density, fleet sizes on a
/// fixed grid) with CPU per simulated second after a warm-up and a least-squares log-log exponent per series.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace hw {

/// Registers the `bench` subcommand on the app; the callback sets `exit_code`.
void add_bench_command(CLI::App& app, int& exit_code);

/// One fit per (planner, dynamics, series) of the series rows (fields vehicles, cpu_per_sim_s, series, ...):
/// exponent = least-squares slope of log(cpu_per_sim_s) on log(vehicles), with its 95 % half-width and R².
nlohmann::json scaling_fits(const nlohmann::json& series);

/// The fits as a Markdown table.
std::string scaling_md(const nlohmann::json& fits);

}  // namespace hw
