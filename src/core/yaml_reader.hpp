#pragma once
/// \file A located YAML reader: typed getters and key checks that report errors at a node's place in its file
/// (FILE:LINE:COL), shared by the scenario loader and the sweep loader.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/param_set.hpp"

namespace hw {

/// Parses YAML text named `name` in messages; throws InputError at the place of a syntax error.
YAML::Node load_yaml(const std::string& text, const std::string& name);

/// Reads typed values out of a YAML tree, throwing InputError at the offending node's line and column.
class YamlReader {
 public:
  /// A reader for a plain file: a node without a place (line < 0) is reported as "FILE: message".
  explicit YamlReader(std::string file);
  /// A reader for a file with `--set` overrides applied: the nodes in `from_cli` and every node without a
  /// place came from the command line and are reported as "FILE (--set): message".
  YamlReader(std::string file, std::vector<YAML::Node> from_cli);

  /// Throws InputError at `n` (see the constructors for nodes that have no place in the file).
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const;
  /// True when `n` came from a `--set` override (only for a reader built with overrides).
  bool from_cli(const YAML::Node& n) const;
  /// 1-based line of `n` in the file, 0 when it came from the command line.
  int line(const YAML::Node& n) const;
  /// 1-based column of `n` in the file, 0 when it came from the command line.
  int col(const YAML::Node& n) const;

  /// Fails unless `n` is a map; `what` is its dotted key.
  void require_map(const YAML::Node& n, const std::string& what) const;
  /// Fails at the second occurrence of a key in `map`; `where` names the map in the message.
  void check_unique(const YAML::Node& map, const std::string& where) const;
  /// check_unique, then fails at the first key of `map` not in `known` (the message lists the known keys).
  void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& where) const;

  /// A finite number (or +-infinity when `allow_inf`); `key` names it in messages.
  double number(const YAML::Node& n, const std::string& key, bool allow_inf = false) const;
  /// A finite number > 0.
  double positive(const YAML::Node& n, const std::string& key) const;
  /// A whole number in [lo, hi].
  long integer(const YAML::Node& n, const std::string& key, long lo, long hi) const;
  /// true or false (YAML spellings).
  bool boolean(const YAML::Node& n, const std::string& key) const;
  /// A scalar, as written.
  std::string string(const YAML::Node& n, const std::string& key) const;
  /// A cell [i, j] inside a `size` x `height` grid (height <= 0: square).
  Cell cell(const YAML::Node& n, const std::string& key, int size, int height = 0) const;
  /// Flattens a map of numbers/booleans (nested maps become dotted keys under `prefix`) into `out`, each entry
  /// remembering its place; top-level keys in `skip` are left out. With `lists`, a list of numbers is kept as a
  /// list entry (the backend decides which keys take one: physics mismatch keys).
  void params(const YAML::Node& map, const std::string& prefix, ParamSet& out, const std::set<std::string>& skip,
              bool lists = false) const;

  /// The file named in messages.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  bool overrides_ = false;       // built with overrides: unplaced nodes are "(--set)"
  std::vector<YAML::Node> cli_;  // nodes that came from --set (their marks point into the override text)
};

}  // namespace hw
