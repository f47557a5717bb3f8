#pragma once
/// \file The states one A* search has reached, in a small open-addressing hash table keyed by the dense state id.
/// A time-augmented search touches a few hundred to a few thousand of the millions of (cell, R, motion, time
/// bucket) states: a dense array over all of them (3.4 M records, 81 MB on 160x160) misses the cache on nearly
/// every touch, while this table starts at 8192 slots of 8 bytes (64 KB) for every search and only grows for the
/// rare large one.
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
  int cell = 0;           ///< cell (dense index) of the state, kept for the search (it fits the padding)
};

/// Dense state id -> SearchState for one search at a time. The states live back to back in the order they were
/// reached; an open-addressing table of 8-byte slots (64 KB at the start of every search: it stays in cache)
/// maps ids to them, and clear() empties just the slots the last search used.
class StateTable {
 public:
  /// Slots every search starts with (a power of two).
  static constexpr std::size_t kInitialSlots = std::size_t{1} << 13;

  /// An empty table of kInitialSlots slots.
  StateTable();
  /// Forgets every state (in O(states of the last search)) and goes back to the initial slots.
  void clear();
  /// The state stored for `id` since the last clear(), or nullptr.
  SearchState* find(int id) {
    for (std::size_t k = home(id);; k = (k + 1) & mask_) {
      const Slot s = slots_[k];
      if (s.index < 0) return nullptr;
      if (s.key == id) return &states_[static_cast<std::size_t>(s.index)];
    }
  }
  /// The state stored for `id`, or a new one (default values, `fresh` set) when there is none. Every pointer
  /// handed out before may be invalid after this call (the states' storage and the slots may grow).
  SearchState& find_or_add(int id, bool& fresh) {
    if (2 * (states_.size() + 1) > mask_ + 1) grow();
    for (std::size_t k = home(id);; k = (k + 1) & mask_) {
      Slot& s = slots_[k];
      if (s.index < 0) {
        s = Slot{id, static_cast<int>(states_.size())};
        used_.push_back(static_cast<std::uint32_t>(k));
        fresh = true;
        return states_.emplace_back();
      }
      if (s.key == id) {
        fresh = false;
        return states_[static_cast<std::size_t>(s.index)];
      }
    }
  }
  /// Position of a state of this table among the states stored since the last clear() (it does not change when
  /// the table grows, unlike the state's address).
  int position(const SearchState& s) const { return static_cast<int>(&s - states_.data()); }
  /// The state at a position() (no lookup of the id).
  SearchState& at(int position) { return states_[static_cast<std::size_t>(position)]; }
  /// States stored since the last clear().
  std::size_t size() const { return states_.size(); }
  /// Slots in use by this search (a power of two; at least twice size()).
  std::size_t slots() const { return mask_ + 1; }

 private:
  struct Slot {
    int key = 0;     // dense state id
    int index = -1;  // position in states_ (-1: empty)
  };
  std::size_t home(int id) const {
    // Fibonacci hashing: the top bits of id * 2^32 / phi spread consecutive ids over the whole table.
    return static_cast<std::size_t>((static_cast<std::uint32_t>(id) * 2654435769u) >> shift_) & mask_;
  }
  void grow();
  void empty_small();  // empties the slots of small_ this search filled (if it still uses small_); forgets used_

  std::vector<Slot> small_;             // the initial slots, kept from search to search (they stay in cache)
  std::vector<Slot> big_;               // a search that outgrew small_ moves here (rebuilt at each growth)
  Slot* slots_ = nullptr;               // small_ or big_
  std::size_t mask_ = 0;                // slots - 1
  int shift_ = 32;                      // 32 - log2(slots)
  std::vector<SearchState> states_;     // the states of this search, in the order they were reached
  std::vector<std::uint32_t> used_;     // slots of small_ filled by this search (emptied again by clear())
};

}  // namespace hw
