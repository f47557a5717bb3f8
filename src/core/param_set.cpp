#include "src/core/param_set.hpp"

#include <cmath>
#include <sstream>

#include "src/core/input_error.hpp"

namespace hw {

double ParamSet::get(const ParamSpec& spec) const {
  auto it = values.find(spec.key);
  if (it == values.end()) return spec.def;
  const Entry& e = it->second;
  if (e.is_list) throw InputError(file, e.line, e.col, std::string("'") + spec.key + "' must be a number");
  if (!std::isfinite(e.value) && !(std::isinf(e.value) && e.value > 0 && std::isinf(spec.max))) {
    throw InputError(file, e.line, e.col, std::string("'") + spec.key + "' must be a finite number");
  }
  if (e.value < spec.min || e.value > spec.max) {
    std::ostringstream os;
    os << "'" << spec.key << "' = " << e.value << " is outside [" << spec.min << ", " << spec.max << "]";
    throw InputError(file, e.line, e.col, os.str());
  }
  return e.value;
}

void ParamSet::check_known(std::span<const ParamSpec> specs, const std::string& where) const {
  for (const auto& [key, e] : values) {
    bool known = false;
    for (const ParamSpec& s : specs) known = known || key == s.key;
    if (!known) {
      std::string list;
      for (const ParamSpec& s : specs) list += (list.empty() ? "" : ", ") + std::string(s.key);
      throw InputError(file, e.line, e.col,
                       "unknown key '" + key + "' in " + where + (list.empty() ? "" : " (known: " + list + ")"));
    }
  }
}

ParamSet ParamSet::merged(const ParamSet& over) const {
  ParamSet out = *this;
  for (const auto& [k, e] : over.values) out.values[k] = e;
  return out;
}

}  // namespace hw
