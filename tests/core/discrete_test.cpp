#include "src/core/discrete.hpp"

#include <gtest/gtest.h>

namespace hw {

TEST(Discrete, MovesOnlyAlongTheOrientationAxis) {
  for (Decision d : {Decision::E, Decision::W}) {
    EXPECT_TRUE(allowed(Orient::H, d));
    EXPECT_FALSE(allowed(Orient::V, d));
  }
  for (Decision d : {Decision::N, Decision::S}) {
    EXPECT_TRUE(allowed(Orient::V, d));
    EXPECT_FALSE(allowed(Orient::H, d));
  }
  for (Orient r : {Orient::H, Orient::V}) {
    EXPECT_TRUE(allowed(r, Decision::Rot));
    EXPECT_TRUE(allowed(r, Decision::Wait));
  }
}

TEST(Discrete, TransitionFunction) {
  const Grid g(6, true);
  const DiscreteState s{{5, 2}, Orient::H};
  EXPECT_EQ(*transition(g, s, Decision::E), (DiscreteState{{0, 2}, Orient::H}));  // wraps
  EXPECT_EQ(*transition(g, s, Decision::W), (DiscreteState{{4, 2}, Orient::H}));
  EXPECT_FALSE(transition(g, s, Decision::N).has_value());
  EXPECT_EQ(*transition(g, s, Decision::Rot), (DiscreteState{{5, 2}, Orient::V}));
  EXPECT_EQ(*transition(g, s, Decision::Wait), s);
  const DiscreteState v{{1, 0}, Orient::V};
  EXPECT_EQ(*transition(g, v, Decision::S), (DiscreteState{{1, 5}, Orient::V}));
  EXPECT_EQ(*transition(g, v, Decision::Rot), (DiscreteState{{1, 0}, Orient::H}));
  const Grid bounded(6, false);
  EXPECT_FALSE(transition(bounded, v, Decision::S).has_value());
  EXPECT_EQ(*transition(bounded, v, Decision::N), (DiscreteState{{1, 1}, Orient::V}));
}

}  // namespace hw
