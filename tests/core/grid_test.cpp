#include "src/core/grid.hpp"

#include <gtest/gtest.h>

namespace hw {

TEST(Grid, WrapDeltaTakesShortestWayRound) {
  Grid g(10, true);
  EXPECT_DOUBLE_EQ(g.delta(0.5, 9.5), -1.0);
  EXPECT_DOUBLE_EQ(g.delta(9.5, 0.5), 1.0);
  EXPECT_EQ(g.idelta(1, 8), -3);
  EXPECT_EQ(g.manhattan({0, 0}, {9, 9}), 2);
}

TEST(Grid, NeighborWrapsOnTorusAndStopsOnBoundedGrid) {
  Grid torus(5, true), bounded(5, false);
  Cell n;
  ASSERT_TRUE(torus.neighbor({4, 2}, Dir::E, n));
  EXPECT_EQ(n, (Cell{0, 2}));
  EXPECT_FALSE(bounded.neighbor({4, 2}, Dir::E, n));
  EXPECT_EQ(torus.cell_at(-0.2, 5.1), (Cell{4, 0}));
}

}  // namespace hw
