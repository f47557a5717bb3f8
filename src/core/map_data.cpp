#include "src/core/map_data.hpp"

#include <algorithm>

namespace hw {

std::string map_to_text(const MapData& map) {
  std::string out;
  std::vector<char> ch(static_cast<std::size_t>(map.width) * map.height, '.');
  for (std::size_t k = 0; k < map.blocked.size() && k < ch.size(); ++k)
    if (map.blocked[k]) ch[k] = '@';
  for (int c : map.endpoints) ch[c] = 'e';
  for (int c : map.homes) ch[c] = 'r';
  for (int j = 0; j < map.height; ++j) {
    out.append(ch.begin() + static_cast<long>(j) * map.width, ch.begin() + static_cast<long>(j + 1) * map.width);
    out.push_back('\n');
  }
  return out;
}

std::vector<int> free_components(const Grid& grid) {
  std::vector<int> comp(grid.cells(), -1);
  std::vector<int> stack;
  int next = 0;
  for (int start = 0; start < grid.cells(); ++start) {
    if (comp[start] >= 0 || grid.blocked(grid.cell(start))) continue;
    comp[start] = next;
    stack.assign(1, start);
    while (!stack.empty()) {
      const Cell c = grid.cell(stack.back());
      stack.pop_back();
      for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
        Cell n;
        if (!grid.neighbor(c, d, n)) continue;
        const int k = grid.index(n);
        if (comp[k] >= 0) continue;
        comp[k] = next;
        stack.push_back(k);
      }
    }
    ++next;
  }
  return comp;
}

}  // namespace hw
