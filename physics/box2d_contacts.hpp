#pragma once
/// \file Contact monitoring of the Box2D backend: a b2ContactListener for contacts in the plane plus an
/// exact wrap-aware overlap test (b2TestOverlap on shifted transforms) for bodies touching across the
/// torus seam, which the planar b2World cannot see. A contact is counted once when a pair starts touching.
#include <box2d/box2d.h>

#include <cstdint>
#include <span>
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/state_hasher.hpp"

namespace hw {

/// User-data tag of obstacle bodies (static boxes of blocked cells): pointer = kObstacleTag | cell index.
inline constexpr std::uintptr_t kObstacleTag = std::uintptr_t{1} << 31;

/// Counts contacts that began, vehicle-vehicle and vehicle-obstacle, in the plane and across the seam
/// (vehicle bodies' user data = vehicle index; obstacles' = kObstacleTag | cell).
class Box2dContactMonitor final : public b2ContactListener {
 public:
  /// A monitor for bodies on `grid`; `vehicle_half_extent` bounds half of a vehicle's AABB side at any
  /// heading (its half-diagonal, skin included), cells. Obstacles are unit boxes.
  Box2dContactMonitor(const Grid& grid, double vehicle_half_extent);
  /// Box2D callback: a pair of fixtures started touching.
  void BeginContact(b2Contact* contact) override;
  /// Box2D callback: a pair of fixtures stopped touching.
  void EndContact(b2Contact* contact) override;
  /// Registers the static obstacle bodies (once, after they are created).
  void set_obstacles(std::span<b2Body* const> obstacles);
  /// Finds the pairs that touch across the seam at the bodies' current poses (call before b2World::Step,
  /// so both tests see the same poses Box2D's collision pass sees).
  void scan_seam(std::span<b2Body* const> bodies);
  /// scan_seam in three stages, for a caller that already walks the bodies (the backend's force pass): begin_seam(),
  /// then note_body(b, its position) for every body in index order, then end_seam(). The same pairs as scan_seam.
  void begin_seam();
  /// Stage 2 of the staged scan: body `b`, whose position is `p` (b->GetPosition()), in index order.
  void note_body(b2Body* b, b2Vec2 p) {
    if (!grid_.wrap()) return;
    const double l = grid_.size();
    if (p.x < reach_) lo_[0].push_back(b);
    if (p.x > l - reach_) hi_[0].push_back(b);
    if (p.y < reach_) lo_[1].push_back(b);
    if (p.y > l - reach_) hi_[1].push_back(b);
  }
  /// Stage 3 of the staged scan: tests the pairs of the bodies noted near the seams' edges.
  void end_seam();
  /// scan_seam's answer by testing every pair of a body near a seam's low edge and one near its high edge (the scan
  /// before it sorted the high edge), for tests: finish_step then counts the same pairs.
  void scan_seam_all_pairs(std::span<b2Body* const> bodies);
  /// After b2World::Step: merges both sets and counts the pairs that were not touching the step before.
  void finish_step();
  /// Vehicle-vehicle contacts that began so far.
  long contacts() const { return contacts_; }
  /// Vehicle-obstacle contacts that began so far.
  long obstacle_contacts() const { return obstacle_contacts_; }
  /// Pairs touching now (sorted keys lo<<32|hi), for tests.
  const std::vector<std::uint64_t>& touching() const { return prev_; }
  /// Adds the state carried from step to step (touching pairs, counts) to `h`.
  void hash_state(StateHasher& h) const {
    h.add_all(std::span<const std::uint64_t>(plane_));
    h.add_all(std::span<const std::uint64_t>(prev_));
    h.add(contacts_);
    h.add(obstacle_contacts_);
  }

 private:
  static std::uint64_t key(std::uint64_t a, std::uint64_t b);
  void test_pair(b2Body* a, b2Body* b, bool across_x);
  void collect_edges(std::span<b2Body* const> bodies, std::size_t n_lo[2], std::size_t n_hi[2]);
  void test_all_pairs(const std::size_t n_lo[2], const std::size_t n_hi[2]);
  /// A body near a seam's high edge, keyed by its coordinate along the seam (the other axis), wrapped into [0, L).
  struct Edge {
    double along;  ///< coordinate along the seam, cells
    b2Body* body;  ///< the body
    bool fixed;    ///< an obstacle (never tested against another obstacle)
  };

  static constexpr double kObstacleHalf = 0.5 + 5e-4;  // half side of an obstacle box, with rounding margin

  Grid grid_;
  double vehicle_half_;  // half AABB side of a vehicle, cells
  double reach_;         // largest centre distance (per axis) at which two bodies can touch, cells
  std::size_t n_lo_[2] = {0, 0}, n_hi_[2] = {0, 0};  // staged scan: obstacles at the head of lo_ / hi_, per axis
  std::vector<std::uint64_t> plane_;  // pairs touching in the plane (listener)
  std::vector<std::uint64_t> seam_;   // pairs touching across the seam (this step's scan)
  std::vector<std::uint64_t> now_;
  std::vector<std::uint64_t> prev_;
  std::vector<b2Body*> lo_[2], hi_[2];                // bodies near the low / high edge, per axis
  std::vector<b2Body*> static_lo_[2], static_hi_[2];  // obstacles near the low / high edge, per axis
  std::vector<Edge> hi_sorted_;                      // scan_seam: hi_[axis] sorted by Edge::along
  long contacts_ = 0;
  long obstacle_contacts_ = 0;
};

}  // namespace hw
