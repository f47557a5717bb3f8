#include "planning/state_table.hpp"

#include <bit>

namespace hw {

StateTable::StateTable() : small_(kInitialSlots) { clear(); }

void StateTable::clear() {
  if (++gen_ == 0) {  // wrapped: slots of 2^32 searches ago would look current
    for (Slot& s : small_) s.gen = 0;
    gen_ = 1;
  }
  slots_ = small_.data();
  mask_ = small_.size() - 1;
  shift_ = 32 - std::countr_zero(small_.size());
  size_ = 0;
}

void StateTable::grow() {
  const std::size_t n = 2 * (mask_ + 1);
  std::vector<Slot> next(n);  // every gen 0: empty for any generation >= 1
  const std::size_t old_mask = mask_;
  Slot* const old = slots_;
  mask_ = n - 1;
  shift_ = 32 - std::countr_zero(n);
  for (std::size_t k = 0; k <= old_mask; ++k) {
    if (old[k].gen != gen_) continue;
    std::size_t j = home(old[k].key);
    while (next[j].gen == gen_) j = (j + 1) & mask_;
    next[j] = old[k];
  }
  big_.swap(next);  // `next` now holds the old big_ (or nothing) and is freed; small_ is left as it was
  slots_ = big_.data();
}

}  // namespace hw
