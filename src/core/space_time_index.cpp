#include "src/core/space_time_index.hpp"

#include <algorithm>
#include <limits>

namespace hw {

SpaceTimeIndex::SpaceTimeIndex(int cells, int vehicles) : cells_(cells), touched_(vehicles) {}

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
  const auto& st = tr.steps;
  for (std::size_t k = 0; k < st.size(); ++k) {
    const int c = grid.index(st[k].s.cell);
    const float t_out = k + 1 < st.size() ? static_cast<float>(st[k + 1].t) : std::numeric_limits<float>::infinity();
    cells_[c].push_back({v, static_cast<float>(st[k].t), t_out, st[k].d, st[k].s});
    if (std::find(touched_[v].begin(), touched_[v].end(), c) == touched_[v].end()) touched_[v].push_back(c);
  }
}

}  // namespace hw
