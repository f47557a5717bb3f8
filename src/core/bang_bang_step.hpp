#pragma once
/// \file bang_bang_advance's definition, inline for the ideal backend's per-vehicle loop (the out-of-line
/// bang_bang_advance in bang_bang.cpp is this same code): one source, so both give the same bits.
#include <algorithm>
#include <cmath>

#include "src/core/bang_bang.hpp"

namespace hw {
namespace bang_bang_detail {

constexpr double kEps = 1e-12;       // a speed this close to a limit (or to 0) counts as on it, cells/s
constexpr double kCurveEps = 1e-12;  // braking distance this close to the distance left: on the switching curve, cells
constexpr double kTimeTol = 1e-9;    // a segment this close to the time to rest is the braking-to-rest one, s
constexpr double kArriveEps = 1e-9;  // at rest this close to the target counts as on it (drift removed), cells
constexpr int kMaxSegments = 8;      // segments followed per call (brake away, accelerate, coast, brake; with slack)

/// The phase of the optimal law: constant acceleration u for at most `duration` seconds.
struct Segment {
  double u;
  double duration;
};

/// Current bang-bang segment for a normalised state (target ahead: e >= 0). Inlined: it runs for every vehicle
/// and physics step.
[[gnu::always_inline]] inline Segment segment_forward(double e, double v, Axis1D a) {
  if (v < -kEps) return {a.u_max, -v / a.u_max};  // moving away: brake to rest first
  v = std::max(v, 0.0);
  const double b = braking_distance(v, a);
  if (b >= e - kCurveEps) {
    // On (or beyond) the switching curve: full braking.
    if (v <= kEps) return {0.0, 0.0};
    return {-a.u_max, v / a.u_max};
  }
  if (v > a.v_max + kEps) return {-a.u_max, (v - a.v_max) / a.u_max};
  if (v < a.v_max - kEps) {
    // Accelerate until the speed limit or the switching curve, whichever comes first.
    const double t_curve = (-v + std::sqrt(v * v + a.u_max * (e - b))) / a.u_max;
    const double t_limit = (a.v_max - v) / a.u_max;
    return {a.u_max, std::min(t_curve, t_limit)};
  }
  return {0.0, (e - b) / std::max(v, kEps)};  // coast at v_max until the switching curve
}

[[gnu::always_inline]] inline Segment segment(Phase1D s, Axis1D a) {
  if (s.e >= 0.0) return segment_forward(s.e, s.v, a);
  Segment g = segment_forward(-s.e, -s.v, a);
  return {-g.u, g.duration};
}

}  // namespace bang_bang_detail

/// bang_bang_advance, inlined into the caller.
[[gnu::always_inline]] inline double bang_bang_advance_inline(Phase1D& s, Axis1D a, double dt) {
  using namespace bang_bang_detail;
  // Two cases that cover about half of all vehicle-steps, computed with exactly the arithmetic of the loop below
  // (so results are bit for bit the same): at rest on the target, and coasting at the speed limit for the whole
  // step (segment_forward's coast branch with a duration of at least dt).
  if (s.e == 0.0 && s.v == 0.0) {
    s = {0.0, 0.0};
    return 0.0;
  }
  {
    const bool fwd = s.e >= 0.0;
    const double e = fwd ? s.e : -s.e;
    const double v = fwd ? s.v : -s.v;
    if (!(v < a.v_max - kEps) && !(v > a.v_max + kEps)) {  // then v > 0, so segment_forward's max(v, 0) is v
      const double b = braking_distance(v, a);
      if (!(b >= e - kCurveEps) && !((e - b) / std::max(v, kEps) < dt)) {
        const double dx = s.v * dt;  // + 0.5 * 0 * dt * dt, which adds nothing
        s.e -= dx;
        return dx;
      }
    }
  }
  double moved = 0.0;
  double left = dt;
  for (int iter = 0; iter < kMaxSegments && left > 0.0; ++iter) {
    const Segment g = segment(s, a);
    if (g.duration <= 0.0 && g.u == 0.0) {
      // At rest on the target.
      moved += s.e;
      s = {0.0, 0.0};
      return moved;
    }
    const double t = std::min(std::max(g.duration, 0.0), left);
    const bool braking_to_rest = g.u != 0.0 && (g.u > 0.0) != (s.v > 0.0) && std::abs(s.v) > kEps &&
                                 std::abs(g.duration - std::abs(s.v) / a.u_max) < kTimeTol;
    const double dx = s.v * t + 0.5 * g.u * t * t;
    s.v += g.u * t;
    s.e -= dx;
    moved += dx;
    left -= t;
    if (braking_to_rest && t >= g.duration) {
      s.v = 0.0;
      if (std::abs(s.e) < kArriveEps) {  // reached the target exactly: remove rounding drift
        moved += s.e;
        s.e = 0.0;
        return moved;
      }
    }
    if (g.duration <= 0.0) break;
  }
  return moved;
}

}  // namespace hw
