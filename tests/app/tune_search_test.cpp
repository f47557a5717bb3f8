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

namespace hw {

// Two peaks in a: a narrow one at 1 (height 1, where the search starts) and a broad, higher one at 3 (height 2).
double two_peaks(double a) { return std::exp(-(a - 1) * (a - 1) / 0.05) + 2 * std::exp(-(a - 3) * (a - 3) / 1.0); }

TEST(TuneMultiStart, FurtherStartsEscapeALocalMaximum) {
  int calls = 0;
  const TuneBatch f = [&](const std::vector<TunePoint>& pts) {
    std::vector<double> s;
    for (const auto& p : pts) {
      ++calls;
      s.push_back(two_peaks(p.at("a")));
    }
    return s;
  };
  const std::vector<TuneParam> params = {{"a", 1.0, 0.0, 100.0}};
  const TuneOutcome one = coordinate_search(params, f, 4, 3);
  EXPECT_NEAR(one.best.at("a"), 1.0, 0.05) << "the single search should stay on the narrow peak";
  calls = 0;
  const MultiStartOutcome r = multi_start_search(params, f, 8, 1, 4, 3);
  ASSERT_EQ(r.starts.size(), 8u);
  EXPECT_EQ(r.starts[0].start.at("a"), 1.0);  // the defaults come first
  EXPECT_NEAR(r.best.best.at("a"), 3.0, 0.1);
  EXPECT_GT(r.best.best_score, 1.9);
  EXPECT_EQ(r.best.start.at("a"), 1.0) << "the outcome compares against the defaults";
  EXPECT_EQ(static_cast<int>(r.points), calls) << "a point is never scored twice across starts";
  EXPECT_EQ(r.best.trace.size(), r.points);
  for (const TuneStart& s : r.starts) {
    EXPECT_GE(s.start.at("a"), 0.25);
    EXPECT_LE(s.start.at("a"), 4.0);
    EXPECT_LE(s.best_score, r.best.best_score);
  }
}

TEST(TuneMultiStart, StartsAreSeededAndOneStartIsThePlainSearch) {
  const std::vector<TuneParam> params = {{"a", 2.0, 0.0, 100.0}, {"b", 0.0, 0.0, 1.0}};
  EXPECT_EQ(tune_starts(params, 5, 3), tune_starts(params, 5, 3));
  EXPECT_NE(tune_starts(params, 5, 3), tune_starts(params, 5, 4));
  for (const TunePoint& p : tune_starts(params, 20, 9)) EXPECT_LE(p.at("b"), 1.0);  // clamped to the range
  const TuneBatch f = [](const std::vector<TunePoint>& pts) {
    std::vector<double> s;
    for (const auto& p : pts) s.push_back(-std::pow(p.at("a") - 5, 2) - std::pow(p.at("b") - 0.5, 2));
    return s;
  };
  const TuneOutcome plain = coordinate_search(params, f, 3, 3);
  const MultiStartOutcome multi = multi_start_search(params, f, 1, 7, 3, 3);
  EXPECT_EQ(multi.best.best, plain.best);
  EXPECT_EQ(multi.best.trace.size(), plain.trace.size());
}

TEST(TuneMultiStart, StartsShareOneCache) {
  // A parameter pinned to one value: every start is the same point, so it is scored once, not once per start.
  int calls = 0;
  const TuneBatch f = [&](const std::vector<TunePoint>& pts) {
    calls += static_cast<int>(pts.size());
    return std::vector<double>(pts.size(), 1.0);
  };
  const MultiStartOutcome r = multi_start_search({{"a", 1.0, 1.0, 1.0}}, f, 4, 1, 2, 2);
  EXPECT_EQ(r.starts.size(), 4u);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(r.points, 1u);
}

}  // namespace hw
