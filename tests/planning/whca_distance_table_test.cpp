// Exact distances on maps with obstacles: BFS tables per target, used by the planners' heuristic.
#include "src/core/distance_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/search_engine.hpp"
#include "src/core/map_generator.hpp"

namespace hw {

TEST(DistanceTable, HeuristicIsExactDistancePlusTurnsAndAdmissible) {
  const MapData m = generate_warehouse(WarehouseParams{});
  const Grid g(m.width, m.height, false, m.blocked);
  const Limits lim;
  SearchEngine engine;
  SearchResult sr;
  struct Free {
    bool admit(int, int, Decision) const { return true; }
    double penalty(const StepQuery&) const { return 0.0; }
  };
  int checked = 0, longer_than_manhattan = 0;
  for (std::size_t k = 0; k + 37 < m.endpoints.size(); k += 37) {
    const Cell a = g.cell(m.endpoints[k]), b = g.cell(m.endpoints[k + 37]);
    const DiscreteState s{a, Orient::H};
    SearchSpec spec;
    spec.start = s;
    spec.goal = b;
    engine.search(g, lim, spec, Free{}, sr);
    ASSERT_TRUE(sr.found);
    const double h = grid_heuristic(g, lim, s, b);
    EXPECT_LE(h, sr.cost + 1e-9);  // admissible
    EXPECT_GE(h, map_distance(g, a, b) / lim.v_max - 1e-9);
    longer_than_manhattan += map_distance(g, a, b) > g.manhattan(a, b);
    ++checked;
  }
  EXPECT_GT(checked, 5);
  EXPECT_GT(longer_than_manhattan, 0);  // the shelves make true distances longer than Manhattan
}

}  // namespace hw
