#include "planning/state_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace hw {
namespace {

// Ids spread like a search's: many ids that share their low bits (one cell in many time buckets) and large ones.
std::vector<int> ids(int n) {
  std::vector<int> out;
  std::uint32_t x = 12345;
  for (int k = 0; k < n; ++k) {
    x = x * 1103515245u + 12345u;
    out.push_back(k % 3 == 0 ? (k / 3) * 153600 : static_cast<int>(x >> 1));  // (k / 3) * 153600 < 2^31
  }
  return out;
}

TEST(StateTable, KeepsEveryStateThroughGrowthAndForgetsThemOnClear) {
  StateTable t;
  const std::vector<int> keys = ids(40000);  // about ten times the initial half-full size: several growths
  int added = 0;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    bool fresh = false;
    SearchState& s = t.find_or_add(keys[k], fresh);
    if (!fresh) continue;  // a repeated pseudo-random id
    ++added;
    s.g = static_cast<double>(k);
    s.parent = static_cast<int>(k) - 1;
    s.closed = k % 2 == 1;
  }
  EXPECT_EQ(t.size(), static_cast<std::size_t>(added));
  EXPECT_GT(t.slots(), StateTable::kInitialSlots);
  EXPECT_GE(t.slots(), 2 * t.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const SearchState* s = t.find(keys[k]);
    ASSERT_NE(s, nullptr) << "id " << keys[k] << " lost";
    const std::size_t first = static_cast<std::size_t>(s->g);  // the first time this id was added
    EXPECT_EQ(keys[first], keys[k]);
    EXPECT_EQ(s->parent, static_cast<int>(first) - 1);
    EXPECT_EQ(s->closed, first % 2 == 1);
  }
  EXPECT_EQ(t.find(7), nullptr);  // never added (7 is no key of ids())
  t.clear();
  EXPECT_EQ(t.size(), 0u);
  EXPECT_EQ(t.slots(), StateTable::kInitialSlots);
  for (int key : keys) EXPECT_EQ(t.find(key), nullptr) << "id " << key << " survived clear()";
}

TEST(StateTable, AStateFoundAgainIsTheSameRecord) {
  StateTable t;
  bool fresh = false;
  t.find_or_add(42, fresh).g = 3.5;
  EXPECT_TRUE(fresh);
  SearchState& again = t.find_or_add(42, fresh);
  EXPECT_FALSE(fresh);
  EXPECT_EQ(again.g, 3.5);
  EXPECT_EQ(t.size(), 1u);
  t.clear();
  t.find_or_add(42, fresh);
  EXPECT_TRUE(fresh) << "a state of the last search counts as new";
  EXPECT_EQ(t.find(42)->g, 0.0);
}

}  // namespace
}  // namespace hw
