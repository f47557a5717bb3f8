#include "src/app/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"
#include "src/core/input_error.hpp"
#include "src/core/text_file.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {
namespace {

/// YAML text of a node: scalars as written, collections in flow style.
std::string yaml_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

/// Flattens nested maps into dotted overrides; sequences and scalars are leaves.
void flatten(const YAML::Node& map, const std::string& prefix, std::vector<Override>& out) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
    if (it->second.IsMap()) flatten(it->second, key, out);
    else out.push_back({key, yaml_text(it->second)});
  }
}

/// Text of a range value: integers without a decimal point.
std::string number_text(double v) {
  if (std::abs(v - std::round(v)) < 1e-9 && std::abs(v) < 1e15) return std::to_string(std::llround(v));
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::vector<std::string> axis_values(const YamlReader& rd, const std::string& key, const YAML::Node& n) {
  std::vector<std::string> out;
  if (n.IsSequence()) {
    if (n.size() == 0) rd.fail(n, "sweep key '" + key + "' has no values");
    for (const auto& v : n) out.push_back(yaml_text(v));
  } else if (n.IsMap()) {
    rd.check_keys(n, {"from", "to", "step"}, "range of '" + key + "'");
    if (!n["from"] || !n["to"]) rd.fail(n, "a range for '" + key + "' needs 'from' and 'to' (and 'step')");
    const double from = rd.number(n["from"], key + ".from");
    const double to = rd.number(n["to"], key + ".to");
    const double step = n["step"] ? rd.number(n["step"], key + ".step") : 1.0;
    if (!(step > 0)) rd.fail(n["step"], "'" + key + ".step' must be positive");
    if (to < from) rd.fail(n["to"], "'" + key + ".to' is below 'from'");
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > 100000) rd.fail(n, "range of '" + key + "' has more than 100000 values");
    for (long k = 0; k < static_cast<long>(count); ++k) out.push_back(number_text(from + k * step));
  } else {
    out.push_back(yaml_text(n));
  }
  return out;
}

std::vector<std::string> string_list(const YamlReader& rd, const YAML::Node& n, const std::string& what) {
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) rd.fail(n, "'" + what + "' must be a name or a list of names");
  for (const auto& v : n) {
    if (!v.IsScalar()) rd.fail(v, "'" + what + "' must be a list of names");
    out.push_back(v.Scalar());
  }
  return out;
}

std::string resolve(const std::string& file, const std::string& rel) {
  namespace fs = std::filesystem;
  fs::path p(rel);
  if (p.is_relative()) p = fs::path(file).parent_path() / p;
  return p.lexically_normal().string();
}

}  // namespace

std::string sweep_override_key(const std::string& key) {
  if (key == "planner") return "planner.name";
  if (key == "vehicles") return "vehicles.count";
  return key;  // seed, duration, dynamics and dotted keys are scenario keys already
}

SweepSpec parse_sweep(const std::string& yaml, const std::string& name) {
  const YAML::Node root = load_yaml(yaml, name);
  if (!root || !root.IsMap()) throw InputError(name, 1, 1, "a sweep file must be a map with 'base' and 'sweep'");
  const YamlReader rd(name);
  rd.check_keys(root, {"base", "by", "include", "set", "sweep", "plot"}, "the sweep file");
  SweepSpec spec;
  spec.file = name;
  if (!root["base"]) throw InputError(name, 1, 1, "missing required key 'base' (the scenario to sweep)");
  if (!root["base"].IsScalar()) rd.fail(root["base"], "'base' must be a file name");
  spec.base = resolve(name, root["base"].Scalar());
  if (const YAML::Node inc = root["include"]) {
    for (const std::string& f : string_list(rd, inc, "include")) {
      const std::vector<Override> ov = fragment_overrides(resolve(name, f));
      spec.fixed.insert(spec.fixed.end(), ov.begin(), ov.end());
    }
  }
  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) rd.fail(set, "'set' must be a map of scenario keys");
    flatten(set, "", spec.fixed);
  }
  const YAML::Node sw = root["sweep"];
  if (!sw) throw InputError(name, 1, 1, "missing required key 'sweep' (a map of keys to lists of values)");
  if (!sw.IsMap() || sw.size() == 0) rd.fail(sw, "'sweep' must be a non-empty map of keys to lists of values");
  for (auto it = sw.begin(); it != sw.end(); ++it) {
    SweepAxis a;
    a.key = it->first.Scalar();
    a.line = rd.line(it->first);
    a.col = rd.col(it->first);
    if (a.key.empty() || a.key.front() == '.' || a.key.back() == '.' || a.key.find("..") != std::string::npos) {
      rd.fail(it->first, "bad sweep key '" + a.key + "'");
    }
    for (const auto& b : spec.axes) {
      if (sweep_override_key(b.key) == sweep_override_key(a.key)) rd.fail(it->first, "key '" + a.key + "' is swept twice");
    }
    a.values = axis_values(rd, a.key, it->second);
    spec.axes.push_back(a);
  }
  if (const YAML::Node by = root["by"]) {
    if (!by.IsMap()) rd.fail(by, "'by' must be a map of swept keys to fragment files");
    for (auto it = by.begin(); it != by.end(); ++it) {
      ByKey b;
      b.key = it->first.Scalar();
      b.line = rd.line(it->first);
      b.col = rd.col(it->first);
      bool swept = false;
      for (const auto& a : spec.axes) swept = swept || a.key == b.key;
      if (!swept) rd.fail(it->first, "'by." + b.key + "': '" + b.key + "' is not a swept key");
      if (!it->second.IsScalar()) rd.fail(it->second, "'by." + b.key + "' must be a file name");
      b.file = resolve(name, it->second.Scalar());
      const YAML::Node f = load_yaml(read_text_file(b.file, "'by' file"), b.file);
      if (!f.IsMap()) throw InputError(b.file, 1, 1, "a 'by' file must map values of '" + b.key + "' to fragments");
      const YamlReader by_rd(b.file);
      for (auto e = f.begin(); e != f.end(); ++e) {
        if (!e->second.IsMap()) by_rd.fail(e->second, "the entry for '" + e->first.Scalar() + "' must be a map of scenario keys");
        std::vector<Override> ov;
        flatten(e->second, "", ov);
        b.entries[e->first.Scalar()] = ov;
      }
      spec.by.push_back(std::move(b));
    }
  }
  if (const YAML::Node pl = root["plot"]) {
    if (!pl.IsMap()) rd.fail(pl, "'plot' must be a map (x, y, series)");
    rd.check_keys(pl, {"series", "x", "y"}, "'plot'");
    for (auto it = pl.begin(); it != pl.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k == "x") {
        if (!it->second.IsScalar()) rd.fail(it->second, "'plot.x' must be a column name");
        spec.plot.x = it->second.Scalar();
      } else if (k == "y") {
        spec.plot.y = string_list(rd, it->second, "plot.y");
      } else if (k == "series") {
        spec.plot.series = string_list(rd, it->second, "plot.series");
      }
    }
  }
  std::size_t total = 1;
  for (const auto& a : spec.axes) {
    total *= a.values.size();
    if (total > 1000000) rd.fail(sw, "the sweep has more than 1000000 runs");
  }
  return spec;
}

std::vector<Override> fragment_overrides(const std::string& path) {
  const YAML::Node frag = load_yaml(read_text_file(path, "YAML fragment"), path);
  if (!frag.IsMap()) throw InputError(path, 1, 1, "an included fragment must be a map of scenario keys");
  std::vector<Override> out;
  flatten(frag, "", out);
  return out;
}

SweepSpec load_sweep(const std::string& path) { return parse_sweep(read_text_file(path, "sweep file"), path); }

std::vector<SweepRun> expand_sweep(const SweepSpec& spec) {
  std::size_t total = 1;
  for (const auto& a : spec.axes) total *= a.values.size();
  std::vector<SweepRun> runs;
  runs.reserve(total);
  std::vector<std::size_t> idx(spec.axes.size(), 0);
  for (std::size_t r = 0; r < total; ++r) {
    SweepRun run;
    run.id = static_cast<int>(r + 1);
    run.overrides = spec.fixed;
    for (const ByKey& b : spec.by) {
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        if (spec.axes[a].key != b.key) continue;
        const std::string& v = spec.axes[a].values[idx[a]];
        const auto it = b.entries.find(v);
        if (it == b.entries.end())
          throw InputError(spec.file, b.line, b.col, "'" + b.file + "' has no entry for " + b.key + " = " + v);
        run.overrides.insert(run.overrides.end(), it->second.begin(), it->second.end());
      }
    }
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const std::string& v = spec.axes[a].values[idx[a]];
      run.values.emplace_back(spec.axes[a].key, v);
      run.overrides.push_back({sweep_override_key(spec.axes[a].key), v});
    }
    runs.push_back(std::move(run));
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      if (++idx[a] < spec.axes[a].values.size()) break;
      idx[a] = 0;
    }
  }
  return runs;
}

void validate_sweep(const SweepSpec& spec, const std::vector<SweepRun>& runs) {
  std::set<std::string> seen;  // the same scenario text (apart from seeds) need not be checked twice
  for (const SweepRun& run : runs) {
    std::string sig;
    for (const auto& o : run.overrides) {
      if (o.key != "seed") sig += o.key + "=" + o.value + "\n";
    }
    if (!seen.insert(sig).second) continue;
    try {
      const Scenario sc = load_scenario(spec.base, planner_catalog(), run.overrides);
      (void)make_simulator(sc);
    } catch (const InputError& e) {
      std::string what;
      for (const auto& [k, v] : run.values) what += (what.empty() ? "" : ", ") + k + "=" + v;
      int line = 1, col = 1;
      if (!spec.axes.empty()) {
        line = spec.axes.front().line;
        col = spec.axes.front().col;
      }
      throw InputError(spec.file, line, col, "run " + std::to_string(run.id) + " (" + what + "): " + e.what());
    }
  }
}

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string("/._-=:,+").find(c) != std::string::npos)) {
      plain = false;
    }
  }
  if (plain) return s;
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string run_command_line(const std::string& exe, const SweepSpec& spec, const SweepRun& run,
                             const std::string& json_path) {
  const std::string base = std::filesystem::absolute(spec.base).lexically_normal().string();
  std::string cmd = shell_quote(exe) + " run " + shell_quote(base);
  for (const auto& o : run.overrides) cmd += " --set " + shell_quote(o.key + "=" + o.value);
  cmd += " --quiet --json " + shell_quote(json_path);
  return cmd;
}

}  // namespace hw
