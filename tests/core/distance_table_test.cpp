// Exact distances on maps with obstacles: BFS tables per target (planners' heuristic, stall detector's progress).
#include "src/core/distance_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace hw {

TEST(DistanceTable, DetoursAroundAWallAndMarksUnreachableCells) {
  // 5 x 3, wall in column 2 on rows 0 and 1: from [0, 0] to [4, 0] the way leads over row 2.
  std::vector<std::uint8_t> blocked(15, 0);
  blocked[0 * 5 + 2] = blocked[1 * 5 + 2] = 1;
  const Grid g(5, 3, false, blocked);
  DistanceTable t(g);
  EXPECT_EQ(t.distance({0, 0}, {4, 0}), 8);  // up 2, across 4, down 2
  EXPECT_EQ(g.manhattan({0, 0}, {4, 0}), 4);
  EXPECT_EQ(t.distance({4, 0}, {4, 0}), 0);
  EXPECT_EQ(t.distance({2, 0}, {4, 0}), DistanceTable::kUnreachable);  // an obstacle cell
  // One table per target, built once.
  t.distance({1, 1}, {4, 0});
  EXPECT_EQ(t.builds(), 1);
  t.distance({1, 1}, {0, 2});
  EXPECT_EQ(t.builds(), 2);
  EXPECT_EQ(t.tables(), 2u);
  // A walled-in cell cannot be reached.
  std::vector<std::uint8_t> pocket(9, 0);
  pocket[1] = pocket[3] = 1;  // [1, 0] and [0, 1] wall in [0, 0]
  const Grid p(3, 3, false, pocket);
  EXPECT_TRUE(std::isinf(map_distance(p, {2, 2}, {0, 0})));
}

}  // namespace hw
