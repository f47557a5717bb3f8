#include "src/core/hub.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hw {

TEST(Hub, GrantsInPathOrderUpToTheFirstTakenCell) {
  const Grid g(10, true);
  Hub hub(g, 2);
  const std::vector<int> a = {1, 2, 3, 4};
  EXPECT_EQ(hub.request(1, std::vector<int>{3}), 1);
  EXPECT_EQ(hub.request(0, a), 2);  // 1, 2 granted; 3 is taken; 4 is not granted although free
  EXPECT_EQ(hub.owner(1), 0);
  EXPECT_EQ(hub.owner(2), 0);
  EXPECT_EQ(hub.owner(3), 1);
  EXPECT_EQ(hub.owner(4), -1);
  EXPECT_EQ(hub.request(0, a), 2);  // asking again changes nothing
  EXPECT_EQ(hub.reserved(0).size(), 2u);
}

TEST(Hub, ReleaseKeepsOnlyWhatIsNamed) {
  const Grid g(10, true);
  Hub hub(g, 2);
  hub.request(0, std::vector<int>{5, 6, 7});
  hub.release_except(0, std::vector<int>{6, 7});
  EXPECT_EQ(hub.owner(5), -1);
  EXPECT_EQ(hub.reserved(0).size(), 2u);
  EXPECT_EQ(hub.request(1, std::vector<int>{5, 6}), 1);  // 5 is free again, 6 still held
}

TEST(Hub, PublishIndexesTrajectoryStaysPerCell) {
  const Grid g(10, true);
  Hub hub(g, 2);
  using D = Decision;
  hub.publish(0, make_trajectory(g, {{0, 0}, Orient::H}, 0.0, {D::E, D::E}, {}, Limits{}));
  const auto stays = hub.index().stays(g.index({1, 0}));
  ASSERT_EQ(stays.size(), 1u);
  EXPECT_EQ(stays[0].vehicle, 0);
  EXPECT_FLOAT_EQ(stays[0].t_in, 1.5f);
  EXPECT_FLOAT_EQ(stays[0].t_out, 3.0f);
  hub.publish(0, make_trajectory(g, {{0, 0}, Orient::H}, 0.0, {D::W}, {}, Limits{}));
  EXPECT_TRUE(hub.index().stays(g.index({1, 0})).empty());
  EXPECT_EQ(hub.index().stays(g.index({9, 0})).size(), 1u);
}

}  // namespace hw
