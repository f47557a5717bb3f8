#include "physics/dynamics_factory.hpp"

#include "physics/box2d_dynamics.hpp"
#include "physics/ideal_dynamics.hpp"
#include "src/core/input_error.hpp"

namespace hw {

std::vector<std::string> dynamics_names() { return {"ideal", "box2d"}; }

std::unique_ptr<Dynamics> make_dynamics(const std::string& name, const DynamicsDef& def, const ParamSet& params,
                                        const std::string& file, int line, int col) {
  if (name == "ideal") {
    params.check_known({}, "'physics' for the ideal backend");
    return std::make_unique<IdealDynamics>(def);
  }
  if (def.limits.unit_time && name != "ideal") {
    throw InputError(file, line, col, "unit-time mode (limits.accel: inf) needs the ideal backend: '" + name +
                                          "' cannot accelerate instantly");
  }
  if (name == "box2d") {
    if (const std::string problem = box2d_def_problem(def); !problem.empty()) throw InputError(file, line, col, problem);
    return std::make_unique<Box2dDynamics>(def, params);
  }
  std::string list;
  for (const auto& n : dynamics_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(line > 0 ? file : file + " (command line)", line, col, "unknown dynamics '" + name + "' (known: " + list + ")");
}

}  // namespace hw
