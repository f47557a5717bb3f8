#include "src/core/space_time_index.hpp"

#include <algorithm>
#include <limits>

namespace hw {

SpaceTimeIndex::SpaceTimeIndex(const Grid& grid, int vehicles)
    : cells_(grid.cells()), cell_of_(grid.cells()), live_(vehicles, 0), touched_(vehicles), mark_(grid.cells()) {
  for (int c = 0; c < grid.cells(); ++c) cell_of_[c] = grid.cell(c);
}

void SpaceTimeIndex::compact(Slot& s) {
  const std::uint32_t* live = live_.data();
  s.list.erase(std::remove_if(s.list.begin(), s.list.end(),
                              [live](const Entry& e) { return live[e.vehicle] != e.serial; }),
               s.list.end());
  s.dead = 0;
}

void SpaceTimeIndex::renumber() {
  // Serials are about to wrap: a dead entry could come alive again when its vehicle is given its serial a second
  // time. Drop the dead entries, give every live one serial 1, and count on from there.
  for (Slot& s : cells_) {
    compact(s);
    for (Entry& e : s.list) e.serial = 1;
  }
  for (std::uint32_t& l : live_) l = l != 0 ? 1 : 0;
  for (Mark& m : mark_) m.serial = 0;
  serial_ = 1;
}

void SpaceTimeIndex::clear(int v) {
  live_[v] = 0;  // every entry of v is dead from now on
  for (const Touch& t : touched_[v]) {
    Slot& s = cells_[t.cell];
    s.dead += t.entries;
    if (2 * static_cast<std::size_t>(s.dead) > s.list.size()) compact(s);  // mostly dead: drop them, keep the order
  }
  touched_[v].clear();
}

void SpaceTimeIndex::publish(const Grid& grid, int v, const Trajectory& tr) {
  clear(v);
  if (serial_ == std::numeric_limits<std::uint32_t>::max()) renumber();
  live_[v] = ++serial_;
  std::vector<Touch>& touched = touched_[v];
  const auto& st = tr.steps;
  for (std::size_t k = 0; k < st.size(); ++k) {
    const int c = grid.index(st[k].s.cell);
    const float t_out = k + 1 < st.size() ? static_cast<float>(st[k + 1].t) : std::numeric_limits<float>::infinity();
    cells_[c].list.push_back({v, static_cast<float>(st[k].t), t_out, serial_, st[k].d, st[k].s.r});
    Mark& m = mark_[c];
    if (m.serial != serial_) {
      m = {serial_, static_cast<std::uint32_t>(touched.size())};
      touched.push_back({c, 1});
    } else {
      ++touched[m.pos].entries;
    }
  }
}

}  // namespace hw
