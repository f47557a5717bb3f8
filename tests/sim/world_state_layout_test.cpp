// VehicleRuntime's layout: the fields every physics step reads and writes for every vehicle share the struct's first
// cache line, the rest of the per-step and per-round fields the second, and the struct is cache-line aligned, so a
// large fleet's per-vehicle loops (run_controllers, advance_executors, wants_plan, refresh_estimate) touch two lines
// per vehicle (docs/performance.md, session 11, 10,000 vehicles with Box2D).
#include <gtest/gtest.h>

#include <cstddef>

#include "src/sim/world_state.hpp"

namespace hw {
namespace {

template <class T>
std::size_t end_of(const VehicleRuntime& r, const T& field) {
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&field) - reinterpret_cast<const char*>(&r)) +
         sizeof(T);
}

TEST(VehicleRuntimeLayout, PerStepFieldsLieInTheFirstTwoCacheLines) {
  EXPECT_EQ(alignof(VehicleRuntime), 64u);
  EXPECT_EQ(sizeof(VehicleRuntime) % 64, 0u);
  const VehicleRuntime r;
  // Line 0: read or written for every vehicle at every step.
  for (std::size_t end : {end_of(r, r.mode), end_of(r, r.active), end_of(r, r.has_target), end_of(r, r.leg_d),
                          end_of(r, r.leg_r), end_of(r, r.aim), end_of(r, r.aim_cell), end_of(r, r.w_cell),
                          end_of(r, r.still_since), end_of(r, r.odometer), end_of(r, r.active_time),
                          end_of(r, r.active_distance)})
    EXPECT_LE(end, 64u);
  // Line 1: the leg's bounds, the other modes' targets, the planning clock.
  for (std::size_t end : {end_of(r, r.leg), end_of(r, r.k), end_of(r, r.leg_end), end_of(r, r.wait_until),
                          end_of(r, r.rotate_to), end_of(r, r.next_plan_at)})
    EXPECT_LE(end, 128u);
  // A vector of them keeps every element on a line boundary.
  const std::vector<VehicleRuntime> fleet(3);
  for (const VehicleRuntime& v : fleet) EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&v) % 64, 0u);
}

}  // namespace
}  // namespace hw
