#pragma once
/// \file Creates a dynamics backend by name ("ideal", "box2d").
#include <memory>
#include <string>
#include <vector>

#include "src/core/dynamics.hpp"
#include "src/core/param_set.hpp"

namespace hw {

/// Names of the available backends.
std::vector<std::string> dynamics_names();

/// The backend called `name` with parameters from the scenario's physics block; throws InputError
/// (at `line`/`col` of `file`) for an unknown name or a bad parameter.
std::unique_ptr<Dynamics> make_dynamics(const std::string& name, const DynamicsDef& def, const ParamSet& params,
                                        const std::string& file = "", int line = 0, int col = 0);

}  // namespace hw
