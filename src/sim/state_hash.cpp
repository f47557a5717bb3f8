#include "src/sim/state_hash.hpp"

#include <cstring>

namespace hw {
namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  }
  template <class T>
  void add(const T& v) {
    bytes(&v, sizeof v);
  }
};

}  // namespace

std::uint64_t state_hash(const Simulator& sim) {
  Fnv f;
  const WorldState& w = sim.world();
  f.add(w.step);
  for (std::size_t v = 0; v < w.states.size(); ++v) {
    const VehicleState& s = w.states[v];
    for (double d : {s.x, s.y, s.theta, s.v, s.omega}) f.add(d);
    const VehicleRuntime& r = w.vehicles[v];
    f.add(static_cast<int>(r.mode));
    f.add(r.missions);
    f.add(r.target.i);
    f.add(r.target.j);
    for (int c : sim.hub().reserved(static_cast<int>(v))) f.add(c);
  }
  return f.h;
}

}  // namespace hw
