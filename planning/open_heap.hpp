#pragma once
/// \file The search's open list: a binary heap of (f, g, id) nodes that pops the least f first and, among equal f,
/// the greatest g. It moves the elements exactly as libstdc++'s std::push_heap / std::pop_heap do with the
/// comparator `a.f > b.f || (a.f == b.f && a.g < b.g)` (the search's open list before), so equal-key nodes pop in
/// the same order and plans do not change; but it compares f and g as one 128-bit unsigned key without branches,
/// which is valid because the search's costs are never negative, -0.0 or NaN (for doubles >= +0.0 the bit patterns
/// order as the values, +inf included).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hw {

/// One open-list entry.
struct OpenNode {
  double f;  ///< g + heuristic, s (>= +0.0, not NaN)
  double g;  ///< cost so far when pushed, s (>= +0.0, not NaN)
  int id;    ///< dense state id
  int slot;  ///< the state's StateTable::position() (not part of the order)
};

/// Min-heap on (f, then greatest g) with std::push_heap / std::pop_heap's exact element moves (see the file comment).
class OpenHeap {
 public:
  /// Removes every node (keeps the storage).
  void clear() { h_.clear(); }
  /// No node left.
  bool empty() const { return h_.empty(); }
  /// Nodes held.
  std::size_t size() const { return h_.size(); }
  /// Adds a node (std::push_heap's sift-up).
  void push(const OpenNode& n) {
    h_.push_back(n);
    sift_up(h_.size() - 1, 0, n);
  }
  /// Removes and returns the first node (std::pop_heap followed by pop_back); the heap must not be empty.
  OpenNode pop() {
    const OpenNode top = h_[0];
    const std::size_t len = h_.size() - 1;  // nodes left after the pop
    if (len > 0) adjust(len, h_[len]);
    h_.pop_back();
    return top;
  }
  /// True when `a` pops after `b`: a.f > b.f, or equal f and a.g < b.g (the comparator the order is defined by).
  static bool after(const OpenNode& a, const OpenNode& b) { return key(a) > key(b); }

 private:
  // (bits of f, complement of the bits of g): larger key pops later.
  static unsigned __int128 key(const OpenNode& n) {
    return (static_cast<unsigned __int128>(std::bit_cast<std::uint64_t>(n.f)) << 64) |
           static_cast<unsigned __int128>(~std::bit_cast<std::uint64_t>(n.g));
  }
  // std::__push_heap: moves the hole at `hole` up while its parent pops after `v`, then stores v there.
  void sift_up(std::size_t hole, std::size_t top, const OpenNode& v) {
    OpenNode* const a = h_.data();
    const unsigned __int128 kv = key(v);
    while (hole > top) {
      const std::size_t parent = (hole - 1) / 2;
      if (!(key(a[parent]) > kv)) break;
      a[hole] = a[parent];
      hole = parent;
    }
    a[hole] = v;
  }
  // std::__adjust_heap from the root over the first `len` nodes with value `v` (the former last node): the hole
  // goes down to a leaf along the earlier-popping child (the right one unless the left pops strictly earlier),
  // then v sifts up from there.
  void adjust(std::size_t len, OpenNode v) {
    OpenNode* const a = h_.data();
    std::size_t hole = 0;
    std::size_t child = 0;
    while (child < (len - 1) / 2) {
      child = 2 * (child + 1);
      child -= static_cast<std::size_t>(key(a[child]) > key(a[child - 1]));
      a[hole] = a[child];
      hole = child;
    }
    // A lone left child at the bottom (even len): the hole moves into it. Without a branch: when there is none,
    // the hole copies itself and stays.
    const bool lone = (len & 1) == 0 && child == (len - 2) / 2;
    const std::size_t next = lone ? 2 * child + 1 : hole;
    a[hole] = a[next];
    hole = next;
    sift_up(hole, 0, v);
  }

  std::vector<OpenNode> h_;
};

}  // namespace hw
