#include "planning/state_table.hpp"

#include <bit>

namespace hw {

StateTable::StateTable() : small_(kInitialSlots) {
  states_.reserve(kInitialSlots / 2);
  used_.reserve(kInitialSlots / 2);
  clear();
}

void StateTable::empty_small() {
  if (slots_ == small_.data()) {
    for (std::uint32_t k : used_) small_[k].index = -1;
  }
  used_.clear();
}

void StateTable::clear() {
  empty_small();
  states_.clear();
  slots_ = small_.data();
  mask_ = small_.size() - 1;
  shift_ = 32 - std::countr_zero(small_.size());
}

void StateTable::grow() {
  const std::size_t n = 2 * (mask_ + 1);
  std::vector<Slot> next(n);  // every slot empty
  const std::size_t old_mask = mask_;
  Slot* const old = slots_;
  mask_ = n - 1;
  shift_ = 32 - std::countr_zero(n);
  for (std::size_t k = 0; k <= old_mask; ++k) {
    if (old[k].index < 0) continue;
    std::size_t j = home(old[k].key);
    while (next[j].index >= 0) j = (j + 1) & mask_;
    next[j] = old[k];
  }
  empty_small();  // leave small_ empty for the next search; big_'s slots are never emptied one by one (it is
                  // rebuilt at the next growth)
  big_.swap(next);  // `next` now holds the old big_ (or nothing) and is freed; small_ is left as it was
  slots_ = big_.data();
}

}  // namespace hw
