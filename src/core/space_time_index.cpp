#include "src/core/space_time_index.hpp"

#include <algorithm>
#include <limits>

namespace hw {

SpaceTimeIndex::SpaceTimeIndex(int cells, int vehicles) : cells_(cells), touched_(vehicles), mark_(cells, 0) {}

void SpaceTimeIndex::clear(int v) {
  for (int c : touched_[v]) {
    auto& list = cells_[c];
    list.erase(std::remove_if(list.begin(), list.end(), [v](const StayInterval& s) { return s.vehicle == v; }),
               list.end());
  }
  touched_[v].clear();
}

void SpaceTimeIndex::publish(const Grid& grid, int v, const Trajectory& tr) {
  clear(v);
  ++serial_;  // cells marked with this serial already list v in touched_[v]
  const auto& st = tr.steps;
  for (std::size_t k = 0; k < st.size(); ++k) {
    const int c = grid.index(st[k].s.cell);
    const float t_out = k + 1 < st.size() ? static_cast<float>(st[k + 1].t) : std::numeric_limits<float>::infinity();
    cells_[c].push_back({v, static_cast<float>(st[k].t), t_out, st[k].d, st[k].s});
    if (mark_[c] != serial_) {
      mark_[c] = serial_;
      touched_[v].push_back(c);
    }
  }
}

}  // namespace hw
