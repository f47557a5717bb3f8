#pragma once
/// \file The states one A* search has reached, in a small open-addressing hash table keyed by the dense state id.
/// A time-augmented search touches a few thousand of the millions of (cell, R, motion, time bucket) states: a dense
/// array over all of them (3.4 M records, 81 MB on 160x160) misses the cache on nearly every touch, while this table
/// starts at 8192 slots (256 KB) for every search and only grows for the rare large one.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hw {

/// What the search keeps per reached state.
struct SearchState {
  double g = 0.0;         ///< cost so far, s
  float t = 0.0f;         ///< time reached, relative to the start of the search, s
  int parent = -1;        ///< id of the predecessor (-1 at the start)
  std::uint8_t dec = 0;   ///< decision that reached the state
  bool closed = false;    ///< expanded already
};

/// Dense state id -> SearchState for one search at a time (clear() forgets all of them in O(1)).
class StateTable {
 public:
  /// Slots every search starts with (a power of two).
  static constexpr std::size_t kInitialSlots = std::size_t{1} << 13;

  /// An empty table of kInitialSlots slots.
  StateTable();
  /// Forgets every state (in O(1): a new generation) and goes back to the initial slots.
  void clear();
  /// The state stored for `id` since the last clear(), or nullptr.
  SearchState* find(int id) {
    for (std::size_t k = home(id);; k = (k + 1) & mask_) {
      Slot& s = slots_[k];
      if (s.gen != gen_) return nullptr;
      if (s.key == id) return &s.state;
    }
  }
  /// The state stored for `id`, or a new one (default values, `fresh` set) when there is none. Grows the table
  /// first when it is half full, so every pointer handed out before is invalid after this call.
  SearchState& find_or_add(int id, bool& fresh) {
    if (2 * (size_ + 1) > mask_ + 1) grow();
    for (std::size_t k = home(id);; k = (k + 1) & mask_) {
      Slot& s = slots_[k];
      if (s.gen != gen_) {
        s = Slot{SearchState{}, id, gen_};
        ++size_;
        fresh = true;
        return s.state;
      }
      if (s.key == id) {
        fresh = false;
        return s.state;
      }
    }
  }
  /// States stored since the last clear().
  std::size_t size() const { return size_; }
  /// Slots in use by this search (a power of two; at least twice size()).
  std::size_t slots() const { return mask_ + 1; }

 private:
  struct Slot {
    SearchState state;
    int key = 0;            // dense state id
    std::uint32_t gen = 0;  // generation that stored it (0: never; a slot of another generation is empty)
  };
  std::size_t home(int id) const {
    // Fibonacci hashing: the top bits of id * 2^32 / phi spread consecutive ids over the whole table.
    return static_cast<std::size_t>((static_cast<std::uint32_t>(id) * 2654435769u) >> shift_) & mask_;
  }
  void grow();

  std::vector<Slot> small_;  // the initial slots, kept from search to search (they stay in cache)
  std::vector<Slot> big_;    // a search that outgrew small_ moves here (rebuilt at each growth)
  Slot* slots_ = nullptr;    // small_ or big_
  std::size_t mask_ = 0;     // slots - 1
  int shift_ = 32;           // 32 - log2(slots)
  std::size_t size_ = 0;
  std::uint32_t gen_ = 1;
};

}  // namespace hw
