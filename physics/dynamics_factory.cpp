#include "physics/dynamics_factory.hpp"

#include "physics/ideal_dynamics.hpp"
#include "src/core/input_error.hpp"

namespace hw {

std::vector<std::string> dynamics_names() { return {"ideal"}; }

std::unique_ptr<Dynamics> make_dynamics(const std::string& name, const DynamicsDef& def, const ParamSet& params,
                                        const std::string& file, int line, int col) {
  if (name == "ideal") {
    params.check_known({}, "'physics' for the ideal backend");
    return std::make_unique<IdealDynamics>(def);
  }
  std::string list;
  for (const auto& n : dynamics_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(line > 0 ? file : file + " (command line)", line, col, "unknown dynamics '" + name + "' (known: " + list + ")");
}

}  // namespace hw
