#include "src/core/map_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <vector>

#include "src/core/input_error.hpp"
#include "src/core/text_file.hpp"

namespace hw {
namespace {

/// The lines of a text without their line ends ("\r\n" accepted).
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      if (!cur.empty() && cur.back() == '\r') cur.pop_back();
      lines.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) {
    if (cur.back() == '\r') cur.pop_back();
    lines.push_back(cur);
  }
  return lines;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

/// Parses a whole non-negative decimal number; -1 if the text is not one.
long parse_count(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  long v = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
    v = v * 10 + (c - '0');
  }
  return v;
}

/// Column (1-based) of the first non-blank character of a line.
int first_col(const std::string& line) {
  std::size_t k = 0;
  while (k < line.size() && std::isspace(static_cast<unsigned char>(line[k]))) ++k;
  return static_cast<int>(k) + 1;
}

std::string shown(char c) {
  if (std::isprint(static_cast<unsigned char>(c))) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned char>(c));
  return buf;
}

/// Reads the H rows of a map body starting at lines[first]; `cell` classifies a character (-1 = invalid).
template <class Classify>
void read_rows(const std::vector<std::string>& lines, std::size_t first, MapData& m, const std::string& name,
               const char* valid, Classify classify) {
  for (int j = 0; j < m.height; ++j) {
    const std::size_t ln = first + j;
    if (ln >= lines.size()) {
      throw InputError(name, static_cast<int>(lines.size()) + 1, 1,
                       "map ends after " + std::to_string(j) + " of " + std::to_string(m.height) + " rows");
    }
    std::string row = lines[ln];
    while (!row.empty() && (row.back() == ' ' || row.back() == '\t')) row.pop_back();
    const int line_no = static_cast<int>(ln) + 1;
    for (int i = 0; i < static_cast<int>(row.size()) && i < m.width; ++i) {
      const int kind = classify(row[i]);
      if (kind < 0) {
        throw InputError(name, line_no, i + 1, "unexpected character " + shown(row[i]) + " in map row " +
                                                   std::to_string(j) + " (expected one of " + valid + ")");
      }
      const int idx = j * m.width + i;
      if (kind == 1) m.blocked[idx] = 1;
      if (kind == 2) m.endpoints.push_back(idx);
      if (kind == 3) m.homes.push_back(idx);
    }
    if (static_cast<int>(row.size()) != m.width) {
      throw InputError(name, line_no, static_cast<int>(std::min<std::size_t>(row.size(), m.width)) + 1,
                       "map row " + std::to_string(j) + " has " + std::to_string(row.size()) + " cells, expected " +
                           std::to_string(m.width));
    }
  }
  for (std::size_t ln = first + m.height; ln < lines.size(); ++ln) {
    if (!trim(lines[ln]).empty()) {
      throw InputError(name, static_cast<int>(ln) + 1, first_col(lines[ln]),
                       "unexpected text after the " + std::to_string(m.height) + " map rows");
    }
  }
}

void check_side(long v, const std::string& what, const std::string& name, int line, int col) {
  if (v < 1 || v > kMaxMapSide) {
    throw InputError(name, line, col, what + " must be a whole number in [1, " + std::to_string(kMaxMapSide) + "]");
  }
}

}  // namespace

MapData parse_movingai_map(const std::string& text, const std::string& name) {
  const std::vector<std::string> lines = split_lines(text);
  MapData m;
  long h = -1, w = -1;
  std::size_t ln = 0;
  bool type_seen = false;
  bool map_seen = false;
  for (; ln < lines.size(); ++ln) {
    const std::string t = trim(lines[ln]);
    const int line_no = static_cast<int>(ln) + 1;
    const int col = first_col(lines[ln]);
    if (t.empty()) continue;
    std::istringstream is(t);
    std::string key, value, extra;
    is >> key >> value >> extra;
    if (key == "map") {
      if (!value.empty()) throw InputError(name, line_no, col, "'map' must be alone on its line");
      map_seen = true;
      ++ln;
      break;
    }
    if (value.empty() || !extra.empty()) {
      throw InputError(name, line_no, col, "expected 'KEY VALUE' (type, height, width) or 'map', got '" + t + "'");
    }
    if (key == "type") {
      if (value != "octile") throw InputError(name, line_no, col, "map type must be 'octile', got '" + value + "'");
      type_seen = true;
    } else if (key == "height") {
      h = parse_count(value);
      check_side(h, "'height'", name, line_no, col);
    } else if (key == "width") {
      w = parse_count(value);
      check_side(w, "'width'", name, line_no, col);
    } else {
      throw InputError(name, line_no, col, "unknown MovingAI header key '" + key + "' (known: type, height, width, map)");
    }
  }
  if (!map_seen) {
    throw InputError(name, static_cast<int>(lines.size()) + 1, 1, "missing 'map' line before the map rows");
  }
  if (!type_seen) throw InputError(name, 1, 1, "missing 'type octile' header line");
  if (h < 0) throw InputError(name, 1, 1, "missing 'height H' header line");
  if (w < 0) throw InputError(name, 1, 1, "missing 'width W' header line");
  m.width = static_cast<int>(w);
  m.height = static_cast<int>(h);
  m.blocked.assign(static_cast<std::size_t>(w) * h, 0);
  read_rows(lines, ln, m, name, "'.', 'G', 'S' free or '@', 'O', 'T', 'W' blocked", [](char c) {
    switch (c) {
      case '.': case 'G': case 'S': return 0;
      case '@': case 'O': case 'T': case 'W': return 1;
      default: return -1;
    }
  });
  return m;
}

MapData parse_kiva_map(const std::string& text, const std::string& name) {
  const std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) throw InputError(name, 1, 1, "empty map file");
  const std::string first = trim(lines[0]);
  const auto comma = first.find(',');
  if (comma == std::string::npos) {
    throw InputError(name, 1, first_col(lines[0]), "expected 'rows,cols' on the first line of a Kiva map");
  }
  const long rows = parse_count(trim(first.substr(0, comma)));
  const long cols = parse_count(trim(first.substr(comma + 1)));
  check_side(rows, "the row count", name, 1, first_col(lines[0]));
  check_side(cols, "the column count", name, 1, static_cast<int>(lines[0].find(',')) + 2);
  static const char* kCountNames[3] = {"endpoint count", "robot count", "max time"};
  for (int k = 0; k < 3; ++k) {
    const std::size_t ln = 1 + k;
    if (ln >= lines.size()) {
      throw InputError(name, static_cast<int>(ln) + 1, 1, std::string("missing the ") + kCountNames[k] + " line");
    }
    if (parse_count(trim(lines[ln])) < 0) {
      throw InputError(name, static_cast<int>(ln) + 1, first_col(lines[ln]),
                       std::string("the ") + kCountNames[k] + " must be a whole number, got '" + trim(lines[ln]) + "'");
    }
  }
  MapData m;
  m.width = static_cast<int>(cols);
  m.height = static_cast<int>(rows);
  m.blocked.assign(static_cast<std::size_t>(cols) * rows, 0);
  read_rows(lines, 4, m, name, "'.' travel, '@' shelf, 'e' endpoint, 'r' home", [](char c) {
    switch (c) {
      case '.': return 0;
      case '@': return 1;
      case 'e': return 2;
      case 'r': return 3;
      default: return -1;
    }
  });
  return m;
}

MapData load_map_file(const std::string& path) {
  const std::string text = read_text_file(path, "map file");
  if (text.find('\0') != std::string::npos) throw InputError(path, 1, 1, "binary data: not a map file");
  std::string head;
  for (char c : text) {
    if (c == '\n') break;
    head.push_back(c);
  }
  head = trim(head);
  if (head.rfind("type", 0) == 0) return parse_movingai_map(text, path);
  if (head.find(',') != std::string::npos) return parse_kiva_map(text, path);
  throw InputError(path, 1, 1, "unknown map format: expected 'type octile' (MovingAI) or 'rows,cols' (Kiva)");
}

}  // namespace hw
