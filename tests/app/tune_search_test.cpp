// Coordinate-wise line search on synthetic score functions with known maxima.
#include <gtest/gtest.h>

#include <cmath>

#include "src/app/tune_search.hpp"

namespace hw {

TEST(TuneSearch, FindsTheMaximumOfASeparableConcaveFunction) {
  // Maximum at a = 7, b = 0.3; starts far away on both.
  int calls = 0;
  const TuneBatch f = [&](const std::vector<TunePoint>& pts) {
    std::vector<double> s;
    for (const auto& p : pts) {
      ++calls;
      s.push_back(-std::pow(p.at("a") - 7.0, 2) - 10 * std::pow(p.at("b") - 0.3, 2));
    }
    return s;
  };
  const TuneOutcome r = coordinate_search({{"a", 1.0, 0.0, 100.0}, {"b", 2.0, 0.0, 10.0}}, f, 4, 8);
  EXPECT_NEAR(r.best.at("a"), 7.0, 0.1);
  EXPECT_NEAR(r.best.at("b"), 0.3, 0.05);
  EXPECT_GT(r.best_score, r.start_score);
  EXPECT_EQ(static_cast<int>(r.trace.size()), calls);  // every evaluated point is traced, none twice
  EXPECT_EQ(r.start.at("a"), 1.0);
}

TEST(TuneSearch, RespectsBoundsAndStartsFromZero) {
  // Increasing in x: the best point is the upper bound; x starts at 0 (additive first step).
  const TuneBatch f = [](const std::vector<TunePoint>& pts) {
    std::vector<double> s;
    for (const auto& p : pts) s.push_back(p.at("x"));
    return s;
  };
  const TuneOutcome r = coordinate_search({{"x", 0.0, 0.0, 5.0}}, f, 3, 3);
  EXPECT_DOUBLE_EQ(r.best.at("x"), 5.0);
  for (const auto& st : r.trace) {
    EXPECT_GE(st.point.at("x"), 0.0);
    EXPECT_LE(st.point.at("x"), 5.0);
  }
}

TEST(TuneSearch, KeepsTheStartWhenNothingIsBetter) {
  const TuneBatch f = [](const std::vector<TunePoint>& pts) {
    std::vector<double> s;
    for (const auto& p : pts) s.push_back(-std::abs(p.at("d") - 4.0));
    return s;
  };
  const TuneOutcome r = coordinate_search({{"d", 4.0, 0.0, 1e6}}, f, 2, 2);
  EXPECT_DOUBLE_EQ(r.best.at("d"), 4.0);
  EXPECT_EQ(r.passes, 1);  // the first pass changed nothing
}

TEST(TuneSearch, InitialStep) {
  EXPECT_DOUBLE_EQ(initial_step(8.0, 0.0, 1e6), 4.0);
  EXPECT_DOUBLE_EQ(initial_step(0.0, 0.0, 1e6), 1.0);
  EXPECT_DOUBLE_EQ(initial_step(0.0, 0.0, 1.0), 0.25);
}

}  // namespace hw
