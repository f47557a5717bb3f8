#include "planning/fha_lanes.hpp"

namespace hw {

bool lane_allows(const Grid& grid, int from, Decision d) {
  if (!is_move(d)) return true;
  const Cell c = grid.cell(from);
  if (d == Decision::E || d == Decision::W) {
    if (!grid.wrap() && (c.j == 0 || c.j == grid.height() - 1)) return true;
    return (d == Decision::E) == (c.j % 2 == 0);
  }
  if (!grid.wrap() && (c.i == 0 || c.i == grid.width() - 1)) return true;
  return (d == Decision::N) == (c.i % 2 == 0);
}

std::string_view lane_rule_name(LaneRule rule) {
  switch (rule) {
    case LaneRule::Parity: return "parity";
    case LaneRule::Aisles: return "aisles";
    case LaneRule::AislesRing: return "aisles+ring";
  }
  return "?";
}

namespace {

constexpr std::uint8_t bit(Dir d) { return static_cast<std::uint8_t>(1u << static_cast<int>(d)); }

// The lines (rows or columns) of a floor: which hold an obstacle, and the bands of obstacle-free lines.
struct Lines {
  std::vector<bool> obstacle;  // per line: holds an obstacle cell
  std::vector<int> band;       // per line: index of its band of adjacent obstacle-free lines (-1: obstacle line)
  std::vector<int> first;      // per band: its first line
  std::vector<int> count;      // per band: its number of lines

  bool narrow(int line) const { return band[line] >= 0 && count[band[line]] <= FhaLanes::kNarrowBand; }
  bool wide(int line) const { return band[line] >= 0 && count[band[line]] > FhaLanes::kNarrowBand; }
  int at(int line) const { return line >= 0 && line < static_cast<int>(band.size()) ? band[line] : -1; }
};

Lines lines_of(const Grid& g, bool rows) {
  const int n = rows ? g.height() : g.width(), across = rows ? g.width() : g.height();
  Lines l;
  l.obstacle.assign(static_cast<std::size_t>(n), false);
  l.band.assign(static_cast<std::size_t>(n), -1);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < across && !l.obstacle[a]; ++b) l.obstacle[a] = g.blocked(rows ? Cell{b, a} : Cell{a, b});
  for (int a = 0; a < n;) {
    if (l.obstacle[a]) {
      ++a;
      continue;
    }
    int b = a;
    while (b < n && !l.obstacle[b]) l.band[b++] = static_cast<int>(l.first.size());
    l.first.push_back(a);
    l.count.push_back(b - a);
    a = b;
  }
  return l;
}

// The positive way (E for rows, N for columns) for line `k` of a band of obstacle-free lines: a narrow band runs
// one way as a whole, bands alternating from the first band (positive) up and from the last band (negative) down,
// so the first and the last band run opposite ways (with an odd number of bands the two in the middle share a
// direction); a wide band (an open area) runs the negative way in its lower half and the positive way in its upper
// half.
bool band_positive(const Lines& l, int k) {
  const int b = l.band[k], bands = static_cast<int>(l.count.size());
  if (l.count[b] <= FhaLanes::kNarrowBand) return 2 * b < bands ? b % 2 == 0 : (bands - 1 - b) % 2 == 1;
  return 2 * (k - l.first[b]) >= l.count[b];
}

// Vertical moves of a cell in a narrow band of obstacle-free columns (a cross-aisle between shelf blocks), column
// band c. Such a column links each row band k to the next, k + 1, through the gap in the obstacle row between them;
// that link runs N iff k + c is odd, so the cross-aisles alternate by link and by column (a serpentine): every
// row band has a way up and a way down at one end. In a row band's own cells the column leads to the links that
// leave it (its bottom row down, the rows above up) and takes no vertical move at an end where links only arrive.
std::uint8_t cross_aisle_moves(const Grid& g, const Lines& rows, int c, Cell x) {
  const auto link_n = [c](int k) { return (k + c) % 2 != 0; };
  const int k = rows.at(x.j);
  if (k < 0) {  // the gap in an obstacle row
    const int below = rows.at(x.j - 1), above = rows.at(x.j + 1);
    if (below >= 0 && above == below + 1) return link_n(below) ? bit(Dir::N) : bit(Dir::S);
    return (x.i % 2 == 0) ? bit(Dir::N) : bit(Dir::S);  // not between two bands: parity
  }
  const int bottom = rows.first[k], top = bottom + rows.count[k] - 1;
  const bool up = rows.at(top + 1) < 0 && rows.at(top + 2) == k + 1 && !g.blocked({x.i, top + 1}) && link_n(k);
  const bool down = rows.at(bottom - 1) < 0 && bottom >= 2 && rows.at(bottom - 2) == k - 1 &&
                    !g.blocked({x.i, bottom - 1}) && !link_n(k - 1);
  if (up && down) return x.j == bottom ? bit(Dir::S) : bit(Dir::N);
  if (up) return bit(Dir::N);
  if (down) return bit(Dir::S);
  return 0;
}

}  // namespace

FhaLanes::FhaLanes(const Grid& grid, LaneRule rule) : rule_(rule), mask_(static_cast<std::size_t>(grid.cells()), 0) {
  const int w = grid.width(), h = grid.height();
  if (rule == LaneRule::Parity) {
    for (int c = 0; c < grid.cells(); ++c)
      for (Decision d : {Decision::N, Decision::S, Decision::E, Decision::W})
        if (lane_allows(grid, c, d)) mask_[static_cast<std::size_t>(c)] |= bit(move_dir(d));
    return;
  }
  const Lines rows = lines_of(grid, true), cols = lines_of(grid, false);
  std::vector<int> cross(static_cast<std::size_t>(w), -1);  // per column: index of its narrow column band
  for (int i = 0, c = -1, last = -2; i < w; ++i)
    if (cols.narrow(i)) {
      if (cols.band[i] != last) ++c;
      last = cols.band[i];
      cross[i] = c;
    }
  const bool ring = rule == LaneRule::AislesRing && !grid.wrap();
  for (int c = 0; c < grid.cells(); ++c) {
    const Cell x = grid.cell(c);
    std::uint8_t m = 0;
    // Horizontal: obstacle-free rows by band; obstacle rows by parity, except where they cross an open area of
    // columns, which takes vertical moves only there (no 2x2 one-way cycle at the edge of an aisle band).
    if (rows.band[x.j] >= 0) m |= band_positive(rows, x.j) ? bit(Dir::E) : bit(Dir::W);
    else if (!cols.wide(x.i)) m |= x.j % 2 == 0 ? bit(Dir::E) : bit(Dir::W);
    // Vertical: open areas by halves, cross-aisles as a serpentine, shelf columns by parity.
    if (cols.wide(x.i)) m |= band_positive(cols, x.i) ? bit(Dir::N) : bit(Dir::S);
    else if (cross[x.i] >= 0) m |= cross_aisle_moves(grid, rows, cross[x.i], x);
    else m |= x.i % 2 == 0 ? bit(Dir::N) : bit(Dir::S);
    if (ring && (x.j == 0 || x.j == h - 1)) m |= bit(Dir::E) | bit(Dir::W);
    if (ring && (x.i == 0 || x.i == w - 1)) m |= bit(Dir::N) | bit(Dir::S);
    mask_[static_cast<std::size_t>(c)] = m;
  }
}

std::optional<LaneGap> find_lane_gap(const Grid& grid, const FhaLanes& lanes, std::span<const int> targets) {
  if (targets.empty()) return std::nullopt;
  const int n = grid.cells();
  // reach[c] bit 1: c reaches targets[0]; bit 2: targets[0] reaches c.
  std::vector<std::uint8_t> reach(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;
  const Decision moves[] = {Decision::N, Decision::S, Decision::E, Decision::W};
  for (const bool forward : {false, true}) {
    const std::uint8_t mark = forward ? 2 : 1;
    reach[static_cast<std::size_t>(targets[0])] |= mark;
    stack.assign(1, targets[0]);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      for (Decision d : moves) {
        // Forward: c -> o along the lanes. Backward: o -> c, i.e. o is one step the other way and allows d.
        Cell nb;
        if (!grid.neighbor(grid.cell(c), forward ? move_dir(d) : opposite(move_dir(d)), nb)) continue;
        const int o = grid.index(nb);
        if (!lanes.allows(forward ? c : o, d)) continue;
        if (reach[static_cast<std::size_t>(o)] & mark) continue;
        reach[static_cast<std::size_t>(o)] |= mark;
        stack.push_back(o);
      }
    }
  }
  for (int c = 0; c < n; ++c)
    if (!grid.blocked(grid.cell(c)) && !(reach[static_cast<std::size_t>(c)] & 1)) return LaneGap{c, targets[0]};
  for (const int t : targets)
    if (!(reach[static_cast<std::size_t>(t)] & 2)) return LaneGap{targets[0], t};
  return std::nullopt;
}

std::optional<LaneRule> choose_lane_rule(const Grid& grid, std::span<const int> targets, LaneGap* gap) {
  if (!grid.has_obstacles()) return LaneRule::Parity;
  std::optional<LaneGap> first;
  for (LaneRule r : {LaneRule::Aisles, LaneRule::AislesRing, LaneRule::Parity}) {
    const std::optional<LaneGap> g = find_lane_gap(grid, FhaLanes(grid, r), targets);
    if (!g) return r;
    if (!first) first = g;
  }
  if (gap) *gap = *first;
  return std::nullopt;
}

}  // namespace hw
