#include "physics/box2d_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace hw {
namespace {

std::uint64_t index_of(b2Body* b) { return static_cast<std::uint64_t>(b->GetUserData().pointer); }

// Shortest signed difference of two coordinates in [0, l) on a torus of side l (no fmod: |b - a| < l).
double wrap_delta(double a, double b, double l) {
  double d = b - a;
  if (d > 0.5 * l) d -= l;
  else if (d < -0.5 * l) d += l;
  return d;
}

}  // namespace

Box2dContactMonitor::Box2dContactMonitor(const Grid& grid, double vehicle_half_extent)
    : grid_(grid),
      vehicle_half_(vehicle_half_extent + 5e-4),
      reach_(std::max(2.0 * vehicle_half_, vehicle_half_ + kObstacleHalf)) {}

std::uint64_t Box2dContactMonitor::key(std::uint64_t a, std::uint64_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

void Box2dContactMonitor::BeginContact(b2Contact* c) {
  plane_.push_back(key(index_of(c->GetFixtureA()->GetBody()), index_of(c->GetFixtureB()->GetBody())));
}

void Box2dContactMonitor::EndContact(b2Contact* c) {
  const std::uint64_t k = key(index_of(c->GetFixtureA()->GetBody()), index_of(c->GetFixtureB()->GetBody()));
  auto it = std::find(plane_.begin(), plane_.end(), k);
  if (it != plane_.end()) {
    *it = plane_.back();
    plane_.pop_back();
  }
}

void Box2dContactMonitor::test_pair(b2Body* a, b2Body* b, bool across_x) {
  // b is near the high edge of the seam's axis, a near the low edge: shift b by -L along that axis and
  // by the shortest wrap-aware offset along the other one.
  const double l = grid_.size();
  const b2Vec2 pa = a->GetPosition();
  const b2Vec2 pb = b->GetPosition();
  double bx = pb.x, by = pb.y;
  if (across_x) {
    bx -= l;
    by = pa.y + wrap_delta(pa.y, pb.y, l);
  } else {
    by -= l;
    bx = pa.x + wrap_delta(pa.x, pb.x, l);
  }
  // Cheap rejection on the centres: closer than the two largest AABB half-sides along both axes.
  const double reach = (index_of(a) & kObstacleTag ? kObstacleHalf : vehicle_half_) +
                       (index_of(b) & kObstacleTag ? kObstacleHalf : vehicle_half_);
  if (std::abs(bx - pa.x) > reach || std::abs(by - pa.y) > reach) return;
  b2Transform xb;
  xb.Set(b2Vec2(static_cast<float>(bx), static_cast<float>(by)), b->GetAngle());
  if (b2TestOverlap(a->GetFixtureList()->GetShape(), 0, b->GetFixtureList()->GetShape(), 0, a->GetTransform(), xb)) {
    seam_.push_back(key(index_of(a), index_of(b)));
  }
}

void Box2dContactMonitor::set_obstacles(std::span<b2Body* const> obstacles) {
  const double l = grid_.size();
  for (int axis = 0; axis < 2; ++axis) {
    static_lo_[axis].clear();
    static_hi_[axis].clear();
    if (!grid_.wrap()) continue;
    for (b2Body* b : obstacles) {
      const double c = axis == 0 ? b->GetPosition().x : b->GetPosition().y;
      if (c < reach_) static_lo_[axis].push_back(b);
      if (c > l - reach_) static_hi_[axis].push_back(b);
    }
  }
}

// The bodies near each seam's low and high edges (obstacles first: n_lo / n_hi of them). Two bodies can touch only
// if their centres are within reach_ along each axis, so a pair across the seam has one centre below reach_ and the
// other above L - reach_. One pass over the bodies for both axes.
void Box2dContactMonitor::collect_edges(std::span<b2Body* const> bodies, std::size_t n_lo[2], std::size_t n_hi[2]) {
  const double l = grid_.size();
  for (int axis = 0; axis < 2; ++axis) {
    lo_[axis].assign(static_lo_[axis].begin(), static_lo_[axis].end());
    hi_[axis].assign(static_hi_[axis].begin(), static_hi_[axis].end());
    n_lo[axis] = lo_[axis].size();
    n_hi[axis] = hi_[axis].size();
  }
  for (b2Body* b : bodies) {
    const b2Vec2 p = b->GetPosition();
    if (p.x < reach_) lo_[0].push_back(b);
    if (p.x > l - reach_) hi_[0].push_back(b);
    if (p.y < reach_) lo_[1].push_back(b);
    if (p.y > l - reach_) hi_[1].push_back(b);
  }
}

void Box2dContactMonitor::scan_seam_all_pairs(std::span<b2Body* const> bodies) {
  seam_.clear();
  if (!grid_.wrap()) return;
  std::size_t n_lo[2], n_hi[2];
  collect_edges(bodies, n_lo, n_hi);
  test_all_pairs(n_lo, n_hi);
}

void Box2dContactMonitor::test_all_pairs(const std::size_t n_lo[2], const std::size_t n_hi[2]) {
  for (int axis = 0; axis < 2; ++axis) {
    const auto& lo = lo_[axis];
    const auto& hi = hi_[axis];
    // Obstacles (the first n_lo / n_hi entries) never move: skip obstacle-obstacle pairs.
    for (std::size_t i = 0; i < lo.size(); ++i)
      for (std::size_t k = (i < n_lo[axis] ? n_hi[axis] : 0); k < hi.size(); ++k)
        if (lo[i] != hi[k]) test_pair(lo[i], hi[k], axis == 0);
  }
}

void Box2dContactMonitor::scan_seam(std::span<b2Body* const> bodies) {
  begin_seam();
  for (b2Body* b : bodies) note_body(b, b->GetPosition());
  end_seam();
}

// The staged scan: the obstacles near each edge first (n_lo_ / n_hi_ of them), then the bodies as note_body sees
// them, in index order (the lists collect_edges builds).
void Box2dContactMonitor::begin_seam() {
  seam_.clear();
  for (int axis = 0; axis < 2; ++axis) {
    lo_[axis].assign(static_lo_[axis].begin(), static_lo_[axis].end());
    hi_[axis].assign(static_hi_[axis].begin(), static_hi_[axis].end());
    n_lo_[axis] = lo_[axis].size();
    n_hi_[axis] = hi_[axis].size();
  }
}

void Box2dContactMonitor::end_seam() {
  if (!grid_.wrap()) return;
  const double l = grid_.size();
  // test_pair keeps a pair only if the centres are within reach_ along the seam too (the wrap-aware offset, to
  // within rounding): so only the high-edge bodies within `window` of a low-edge body along the seam are tested,
  // found by binary search in the high edge sorted along the seam. On a map too small for the window to be less
  // than half a lap, every pair, as scan_seam_all_pairs.
  const double window = reach_ + 1e-3;
  if (2.0 * window >= l) {
    test_all_pairs(n_lo_, n_hi_);
    return;
  }
  auto wrapped = [l](double c) { return c < 0.0 ? c + l : (c >= l ? c - l : c); };
  for (int axis = 0; axis < 2; ++axis) {
    const bool across_x = axis == 0;
    const auto& lo = lo_[axis];
    const auto& hi = hi_[axis];
    hi_sorted_.clear();
    for (std::size_t k = 0; k < hi.size(); ++k) {
      const b2Vec2 p = hi[k]->GetPosition();
      hi_sorted_.push_back({wrapped(across_x ? p.y : p.x), hi[k], k < n_hi_[axis]});
    }
    std::sort(hi_sorted_.begin(), hi_sorted_.end(), [](const Edge& a, const Edge& b) { return a.along < b.along; });
    auto first_at = [this](double c) {
      return std::lower_bound(hi_sorted_.begin(), hi_sorted_.end(), c,
                              [](const Edge& e, double v) { return e.along < v; });
    };
    for (std::size_t i = 0; i < lo.size(); ++i) {
      b2Body* a = lo[i];
      const bool fixed = i < n_lo_[axis];
      const b2Vec2 p = a->GetPosition();
      const double c = wrapped(across_x ? p.y : p.x);
      auto test_range = [&](double from, double to) {  // high-edge bodies with along in [from, to]
        for (auto it = first_at(from); it != hi_sorted_.end() && it->along <= to; ++it)
          if (!(fixed && it->fixed) && it->body != a) test_pair(a, it->body, across_x);
      };
      // [c - window, c + window] on the lap [0, L): one range, or two where it wraps past 0 or L.
      if (c - window < 0.0) {
        test_range(c - window + l, l);
        test_range(0.0, c + window);
      } else if (c + window >= l) {
        test_range(c - window, l);
        test_range(0.0, c + window - l);
      } else {
        test_range(c - window, c + window);
      }
    }
  }
}

void Box2dContactMonitor::finish_step() {
  now_.assign(plane_.begin(), plane_.end());
  now_.insert(now_.end(), seam_.begin(), seam_.end());
  std::sort(now_.begin(), now_.end());
  now_.erase(std::unique(now_.begin(), now_.end()), now_.end());
  // New pairs: in now_ but not in prev_ (both sorted).
  auto p = prev_.begin();
  for (std::uint64_t k : now_) {
    while (p != prev_.end() && *p < k) ++p;
    if (p == prev_.end() || *p != k) {
      // The larger member of the key is the obstacle, if any (its tag bit makes it the largest).
      if ((k & 0xffffffffu) & kObstacleTag) ++obstacle_contacts_; else ++contacts_;
    }
  }
  std::swap(prev_, now_);
}

}  // namespace hw
