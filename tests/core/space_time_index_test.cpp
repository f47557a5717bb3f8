#include "src/core/space_time_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "src/core/rng.hpp"

namespace hw {
namespace {

// The index as it was before lazy removal: per cell a list in publish order, a vehicle's entries erased at once.
struct ReferenceIndex {
  std::vector<std::vector<StayInterval>> cells;
  explicit ReferenceIndex(int n) : cells(n) {}
  void clear(int v) {
    for (auto& l : cells)
      l.erase(std::remove_if(l.begin(), l.end(), [v](const StayInterval& s) { return s.vehicle == v; }), l.end());
  }
  void publish(const Grid& g, int v, const Trajectory& tr) {
    clear(v);
    for (std::size_t k = 0; k < tr.steps.size(); ++k) {
      const float t_out = k + 1 < tr.steps.size() ? static_cast<float>(tr.steps[k + 1].t)
                                                  : std::numeric_limits<float>::infinity();
      cells[g.index(tr.steps[k].s.cell)].push_back(
          {v, static_cast<float>(tr.steps[k].t), t_out, tr.steps[k].d, tr.steps[k].s});
    }
  }
};

// A random walk of up to 30 steps (moves, turns and waits; cells may repeat, as on a detour or a back-off).
Trajectory random_trajectory(const Grid& g, Rng& rng, double t0) {
  Trajectory tr;
  DiscreteState s{g.cell(static_cast<int>(rng.below(g.cells()))), rng.below(2) ? Orient::H : Orient::V};
  double t = t0;
  const int n = static_cast<int>(rng.below(30));
  for (int k = 0; k < n; ++k) {
    const int pick = static_cast<int>(rng.below(4));
    Decision d = pick == 0 ? Decision::Rot : pick == 1 ? Decision::Wait
                 : s.r == Orient::H ? (rng.below(2) ? Decision::E : Decision::W)
                                    : (rng.below(2) ? Decision::N : Decision::S);
    tr.steps.push_back({s, t, d, d == Decision::Wait ? 1.0 : 0.0});
    s = *transition(g, s, d);
    t += 0.5 + rng.uniform();
  }
  tr.steps.push_back({s, t, Decision::Wait, 0.0});
  return tr;
}

void expect_same(const SpaceTimeIndex& index, const ReferenceIndex& ref, const Grid& g, int round) {
  for (int c = 0; c < g.cells(); ++c) {
    const auto stays = index.stays(c);
    const auto& want = ref.cells[c];
    ASSERT_EQ(stays.size(), want.size()) << "cell " << c << " after round " << round;
    ASSERT_EQ(stays.empty(), want.empty());
    std::size_t k = 0;
    for (const StayInterval& s : stays) {
      ASSERT_LT(k, want.size()) << "cell " << c << " yields more stays than size() says";
      const StayInterval& w = want[k++];
      ASSERT_EQ(s.vehicle, w.vehicle) << "cell " << c << " entry " << k - 1 << " after round " << round;
      ASSERT_EQ(s.t_in, w.t_in);
      ASSERT_EQ(s.t_out, w.t_out);
      ASSERT_EQ(s.d, w.d);
      ASSERT_EQ(s.s, w.s);
    }
    ASSERT_EQ(k, want.size());
    if (!want.empty()) {
      ASSERT_EQ(stays.front().vehicle, want.front().vehicle);
      ASSERT_EQ(stays.back().vehicle, want.back().vehicle);
      ASSERT_EQ(stays.back().t_in, want.back().t_in);
    }
  }
}

TEST(SpaceTimeIndex, LazyRemovalListsExactlyWhatEagerRemovalLists) {
  const Grid g(6, true);  // few cells, so that many vehicles share cells and lists are compacted often
  const int vehicles = 12;
  SpaceTimeIndex index(g, vehicles);
  ReferenceIndex ref(g.cells());
  Rng rng(7);
  for (int round = 0; round < 3000; ++round) {
    const int v = static_cast<int>(rng.below(vehicles));
    if (rng.below(8) == 0) {
      index.clear(v);
      ref.clear(v);
    } else {
      const Trajectory tr = random_trajectory(g, rng, 0.1 * round);
      index.publish(g, v, tr);
      ref.publish(g, v, tr);
    }
    if (round % 50 == 0 || round > 2950) expect_same(index, ref, g, round);
    if (HasFatalFailure()) return;
  }
}

TEST(SpaceTimeIndex, ACopyIsIndependentOfItsOriginal) {
  const Grid g(4, true);
  SpaceTimeIndex index(g, 2);
  using D = Decision;
  index.publish(g, 0, make_trajectory(g, {{0, 0}, Orient::H}, 0.0, {D::E, D::E}, {}, Limits{}));
  const SpaceTimeIndex copy = index;
  index.publish(g, 0, make_trajectory(g, {{0, 0}, Orient::H}, 0.0, {D::W}, {}, Limits{}));
  EXPECT_EQ(copy.stays(g.index({1, 0})).size(), 1u);
  EXPECT_EQ(index.stays(g.index({1, 0})).size(), 0u);
}

}  // namespace
}  // namespace hw
