#pragma once
/// \file Named numeric parameters read from YAML, with their source locations, range checks and
/// detection of unknown keys.
#include <map>
#include <span>
#include <string>
#include <vector>

namespace hw {

/// Declaration of one parameter: its key, default, valid range and a one-line description.
struct ParamSpec {
  const char* key;   ///< dotted key, e.g. "delta_h" or "congestion.tau"
  double def;        ///< default value
  double min;        ///< smallest valid value
  double max;        ///< largest valid value
  const char* doc;   ///< one-line description with units
};

/// Flat map of dotted keys to numbers, each remembering where it was written.
class ParamSet {
 public:
  /// One value and its location.
  struct Entry {
    double value = 0.0;  ///< the number (booleans are 0/1)
    int line = 0;        ///< 1-based line, 0 when it came from the command line
    int col = 0;         ///< 1-based column
    bool is_list{false};        ///< true when the value was a list of numbers (only blocks that allow lists)
    std::vector<double> list{}; ///< the numbers of a list value
  };
  /// File the values came from (for error messages).
  std::string file;
  /// Values by dotted key.
  std::map<std::string, Entry> values;

  /// Value of `key`, or the spec's default; throws InputError if outside [min, max] or a list.
  double get(const ParamSpec& spec) const;
  /// Throws InputError naming the first key that no spec in `specs` declares; `where` names the block.
  void check_known(std::span<const ParamSpec> specs, const std::string& where) const;
  /// Copy of this set with the entries of `over` replacing or adding to its own.
  ParamSet merged(const ParamSet& over) const;
};

}  // namespace hw
