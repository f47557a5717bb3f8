#include "src/core/trajectory.hpp"

#include <gtest/gtest.h>

namespace hw {

TEST(Trajectory, TimingModelCellsTurnsAndWaits) {
  const Grid g(20, true);
  const Limits lim;
  using D = Decision;
  // E E E, turn, N, wait 2 s, N: legs of 3 and 1 and 1 cells.
  const Trajectory tr = make_trajectory(g, {{0, 0}, Orient::H}, 10.0, {D::E, D::E, D::E, D::Rot, D::N, D::Wait, D::N},
                                        {2.0}, lim);
  ASSERT_EQ(tr.steps.size(), 8u);
  EXPECT_DOUBLE_EQ(tr.steps[0].t, 10.0);
  EXPECT_DOUBLE_EQ(tr.steps[1].t, 11.5);  // first cell: 1 s + 0.5 s acceleration
  EXPECT_DOUBLE_EQ(tr.steps[2].t, 12.5);
  EXPECT_DOUBLE_EQ(tr.steps[3].t, 14.0);  // last cell: + 0.5 s deceleration (3 cells = 4 s)
  EXPECT_DOUBLE_EQ(tr.steps[4].t, 15.0);  // turn 1 s
  EXPECT_DOUBLE_EQ(tr.steps[5].t, 17.0);  // one cell rest to rest 2 s
  EXPECT_DOUBLE_EQ(tr.steps[6].t, 19.0);  // wait 2 s
  EXPECT_DOUBLE_EQ(tr.arrival(), 21.0);
  EXPECT_EQ(tr.steps.back().s, (DiscreteState{{3, 2}, Orient::V}));
  EXPECT_EQ(tr.steps.back().d, D::Wait);
  EXPECT_TRUE(ends_leg(tr, 2));
  EXPECT_FALSE(ends_leg(tr, 1));
}

TEST(Trajectory, ReversingIsABreakPoint) {
  const Grid g(20, true);
  using D = Decision;
  const Trajectory tr = make_trajectory(g, {{5, 5}, Orient::H}, 0.0, {D::E, D::W}, {}, Limits{});
  EXPECT_TRUE(ends_leg(tr, 0));
  EXPECT_DOUBLE_EQ(tr.arrival(), 4.0);
}

}  // namespace hw
