#pragma once
/// \file The floor sections of a scenario: `grid:` or `map:` (size, obstacles, endpoints, homes), and the check
/// that every random target and start is reachable. Part of the scenario loader (scenario.cpp).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/scenario.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {

/// The floor as later sections need it: the grid, its connected parts and where to report floor errors.
struct Floor {
  Grid world;               ///< the grid of the scenario
  std::vector<int> comp;    ///< connected part of each cell (free_components; -1 for obstacles)
  long cells = 0;           ///< free cells
  int height = 0;           ///< rows of the grid, cells
  YAML::Node grid;          ///< the `grid:` section (may be undefined)
  YAML::Node map;           ///< the `map:` section (may be undefined)
};

/// "[i, j]" for messages.
std::string cell_text(Cell c);

/// Reads `grid:` (size, wrap, obstacles) or `map:` ({file: PATH} or {warehouse: {...}}) with `grid.obstacles`
/// on top into `sc`; fails when neither is given or no cell is free.
Floor parse_floor(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Fails unless every random target and every random start lies in one connected part of the floor (run after
/// the vehicles and missions are read).
void check_reachable(const YamlReader& rd, YAML::Node root, const Floor& floor, const Scenario& sc);

}  // namespace hw
