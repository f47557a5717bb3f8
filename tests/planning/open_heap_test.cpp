#include "planning/open_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace hw {
namespace {

// The search's open list before OpenHeap: std::push_heap / std::pop_heap with this comparator.
bool std_after(const OpenNode& a, const OpenNode& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); }

// Costs from a few values (many exact ties of f, of g and of both), +0.0 and +inf included.
double cost(std::uint32_t& x) {
  x = x * 1103515245u + 12345u;
  const std::uint32_t k = (x >> 16) % 12;
  if (k == 11) return std::numeric_limits<double>::infinity();
  return 0.5 * static_cast<double>(k);
}

TEST(OpenHeap, PopsInStdHeapOrderThroughTiesAndInterleavedPushes) {
  std::uint32_t x = 2024;
  for (int round = 0; round < 200; ++round) {
    OpenHeap heap;
    std::vector<OpenNode> ref;
    int next_id = 0;
    const int ops = 50 + round * 10;
    for (int op = 0; op < ops; ++op) {
      x = x * 1103515245u + 12345u;
      const bool push = ref.empty() || (x >> 16) % 5 < 3;  // the heap grows, as a search's does
      if (push) {
        const double g = cost(x);
        const double f = g + cost(x);
        const OpenNode n{f, g, next_id++, 0};
        heap.push(n);
        ref.push_back(n);
        std::push_heap(ref.begin(), ref.end(), std_after);
      } else {
        std::pop_heap(ref.begin(), ref.end(), std_after);
        const OpenNode want = ref.back();
        ref.pop_back();
        const OpenNode got = heap.pop();
        ASSERT_EQ(got.id, want.id) << "round " << round << " op " << op;
        ASSERT_EQ(got.f, want.f);
        ASSERT_EQ(got.g, want.g);
      }
      ASSERT_EQ(heap.size(), ref.size());
    }
    while (!ref.empty()) {  // drain: every length down to 1, even and odd
      std::pop_heap(ref.begin(), ref.end(), std_after);
      ASSERT_EQ(heap.pop().id, ref.back().id) << "round " << round << " draining at " << ref.size();
      ref.pop_back();
    }
    EXPECT_TRUE(heap.empty());
  }
}

TEST(OpenHeap, OrdersLikeTheComparatorOnNonNegativeCosts) {
  const double inf = std::numeric_limits<double>::infinity();
  const double vals[] = {0.0, 1e-300, 0.25, 1.0, 1.0000000000000002, 3.5, 1e7, inf};
  for (double f1 : vals) {
    for (double g1 : vals) {
      for (double f2 : vals) {
        for (double g2 : vals) {
          const OpenNode a{f1, g1, 0, 0}, b{f2, g2, 1, 0};
          EXPECT_EQ(OpenHeap::after(a, b), std_after(a, b)) << f1 << " " << g1 << " / " << f2 << " " << g2;
        }
      }
    }
  }
}

}  // namespace
}  // namespace hw
