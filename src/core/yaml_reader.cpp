#include "src/core/yaml_reader.hpp"

#include <cmath>

#include "src/core/input_error.hpp"

namespace hw {

YAML::Node load_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, "cannot read YAML: " + e.msg);
  }
}

YamlReader::YamlReader(std::string file) : file_(std::move(file)) {}

YamlReader::YamlReader(std::string file, std::vector<YAML::Node> from_cli)
    : file_(std::move(file)), overrides_(true), cli_(std::move(from_cli)) {}

void YamlReader::fail(const YAML::Node& n, const std::string& msg) const {
  const YAML::Mark m = n.Mark();
  if (from_cli(n)) throw InputError(file_ + " (--set)", 0, 0, msg);
  if (m.line < 0) throw InputError(file_, 0, 0, msg);
  throw InputError(file_, m.line + 1, m.column + 1, msg);
}

bool YamlReader::from_cli(const YAML::Node& n) const {
  if (!overrides_) return false;
  bool cli = n.Mark().line < 0;
  for (const YAML::Node& c : cli_) cli = cli || c.is(n);
  return cli;
}

int YamlReader::line(const YAML::Node& n) const { return from_cli(n) ? 0 : n.Mark().line + 1; }

int YamlReader::col(const YAML::Node& n) const { return from_cli(n) ? 0 : n.Mark().column + 1; }

void YamlReader::require_map(const YAML::Node& n, const std::string& what) const {
  if (!n.IsMap()) fail(n, "'" + what + "' must be a map");
}

void YamlReader::check_unique(const YAML::Node& map, const std::string& where) const {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!seen.insert(it->first.Scalar()).second) fail(it->first, "duplicate key '" + it->first.Scalar() + "' in " + where);
  }
}

void YamlReader::check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& where) const {
  check_unique(map, where);
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!known.count(k)) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      fail(it->first, "unknown key '" + k + "' in " + where + " (known: " + list + ")");
    }
  }
}

double YamlReader::number(const YAML::Node& n, const std::string& key, bool allow_inf) const {
  if (!n.IsScalar()) fail(n, "'" + key + "' must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, "'" + key + "' must be a number, got '" + n.Scalar() + "'");
  }
  if (std::isnan(v) || (std::isinf(v) && !allow_inf)) fail(n, "'" + key + "' must be a finite number");
  return v;
}

double YamlReader::positive(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v > 0)) fail(n, "'" + key + "' must be positive, got " + n.Scalar());
  return v;
}

long YamlReader::integer(const YAML::Node& n, const std::string& key, long lo, long hi) const {
  const double v = number(n, key);
  if (v != std::floor(v)) fail(n, "'" + key + "' must be an integer, got " + n.Scalar());
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    fail(n, "'" + key + "' = " + n.Scalar() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<long>(v);
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, "'" + key + "' must be true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, "'" + key + "' must be true or false, got '" + n.Scalar() + "'");
  }
}

std::string YamlReader::string(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, "'" + key + "' must be a string");
  return n.Scalar();
}

Cell YamlReader::cell(const YAML::Node& n, const std::string& key, int size, int height) const {
  // Coordinates are read as integers in this range first, so that a huge value is reported as outside the grid
  // rather than overflowing.
  constexpr long kCoordLimit = 1000000000L;  // cells
  if (height <= 0) height = size;
  if (!n.IsSequence() || n.size() != 2) fail(n, "'" + key + "' must be a cell [i, j]");
  const long i = integer(n[0], key + "[0]", -kCoordLimit, kCoordLimit);
  const long j = integer(n[1], key + "[1]", -kCoordLimit, kCoordLimit);
  if (i < 0 || j < 0 || i >= size || j >= height) {
    fail(n, "'" + key + "' = [" + std::to_string(i) + ", " + std::to_string(j) + "] is outside the " +
                std::to_string(size) + "x" + std::to_string(height) + " grid");
  }
  return {static_cast<int>(i), static_cast<int>(j)};
}

void YamlReader::params(const YAML::Node& map, const std::string& prefix, ParamSet& out,
                        const std::set<std::string>& skip, bool lists) const {
  check_unique(map, prefix.empty() ? "a parameter block" : "'" + prefix + "'");
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (prefix.empty() && skip.count(k)) continue;
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    const YAML::Node v = it->second;
    if (v.IsMap()) {
      params(v, key, out, skip, lists);
      continue;
    }
    ParamSet::Entry e;
    e.line = line(v);
    e.col = col(v);
    if (lists && v.IsSequence()) {
      if (v.size() == 0) fail(v, "'" + key + "' must be a non-empty list of numbers");
      e.is_list = true;
      for (std::size_t k = 0; k < v.size(); ++k) e.list.push_back(number(v[k], key + "[" + std::to_string(k) + "]"));
      out.values[key] = e;
      continue;
    }
    if (!v.IsScalar()) fail(v, "'" + key + "' must be a number");
    bool b = false;
    if (YAML::convert<bool>::decode(v, b) && v.Scalar() != "0" && v.Scalar() != "1") {
      e.value = b ? 1.0 : 0.0;
    } else {
      e.value = number(v, key, true);
    }
    out.values[key] = e;
  }
}

}  // namespace hw
