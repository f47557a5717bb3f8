#pragma once
/// \file FNV-1a accumulator over exact bytes, used by the simulator's state hash and by dynamics backends to
/// add their internal state to it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace hw {

/// Incremental 64-bit FNV-1a hash of values' exact bit patterns (doubles by bits, not by value).
class StateHasher {
 public:
  /// Adds `n` raw bytes.
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h_ ^= c[k];
      h_ *= 1099511628211ull;
    }
  }
  /// Adds one trivially copyable value without padding (numbers, enums).
  template <class T>
  void add(const T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "add() takes numbers and enums; hash fields");
    bytes(&v, sizeof v);
  }
  /// Adds a sequence of numbers, preceded by its length.
  template <class T>
  void add_all(std::span<const T> s) {
    add(static_cast<std::uint64_t>(s.size()));
    for (const T& v : s) add(v);
  }
  /// The hash so far.
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;  // FNV-1a 64-bit offset basis
};

}  // namespace hw
