#pragma once
/// \file The constant inputs of a run that every part of the simulator reads (the model beside WorldState).
#include "src/core/grid.hpp"
#include "src/core/planner.hpp"
#include "src/core/scenario.hpp"

namespace hw {

/// Read-only view of the model: the scenario, its grid, the planners' shared options and the backend's tolerances.
struct SimModel {
  const Scenario& sc;        ///< the scenario (vehicles, limits, faults, monitor settings)
  const Grid& grid;          ///< the grid built from it
  const PlannerOptions& opt; ///< re-planning and congestion options
  double arrive_tol = 1e-9;  ///< dynamics backend: position tolerance for "arrived", cells
  double rest_tol = 1e-9;    ///< dynamics backend: speed tolerance for "at rest", cells/s (rad/s)
};

/// Centre coordinate of cell column or row `i`, cells.
inline double cell_centre(int i) { return i + 0.5; }

}  // namespace hw
