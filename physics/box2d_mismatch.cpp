#include "physics/box2d_mismatch.hpp"

#include <cmath>
#include <sstream>

#include "src/core/input_error.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

constexpr std::uint64_t kSpreadSalt = 0x5B2EAD5CA1Eull;  // spread stream seed = scenario seed ^ this

enum Key { kMass, kLinDamp, kAngDamp, kDelay, kPosNoise, kHeadNoise, kForceLimit, kKeys };

void set(Mismatch& m, int key, double v) {
  switch (key) {
    case kMass: m.mass_scale = v; break;
    case kLinDamp: m.linear_damping = v; break;
    case kAngDamp: m.angular_damping = v; break;
    case kDelay: m.delay_steps = static_cast<int>(v); break;
    case kPosNoise: m.position_noise = v; break;
    case kHeadNoise: m.heading_noise = v; break;
    default: m.force_limit_scale = v; break;
  }
}

void check_value(const ParamSet& p, const ParamSet::Entry& e, const ParamSpec& spec, double v, const std::string& what) {
  if (!std::isfinite(v)) throw InputError(p.file, e.line, e.col, "'" + what + "' must be a finite number");
  if (v < spec.min || v > spec.max) {
    std::ostringstream os;
    os << "'" << what << "' = " << v << " is outside [" << spec.min << ", " << spec.max << "]";
    throw InputError(p.file, e.line, e.col, os.str());
  }
  if (std::string(spec.key) == "delay_steps" && v != std::floor(v)) {
    std::ostringstream os;
    os << "'" << what << "' must be a whole number of physics steps, got " << v;
    throw InputError(p.file, e.line, e.col, os.str());
  }
}

}  // namespace

bool Mismatch::nominal() const {
  return mass_scale == 1.0 && linear_damping == 0.0 && angular_damping == 0.0 && delay_steps == 0 &&
         position_noise == 0.0 && heading_noise == 0.0 && force_limit_scale == 1.0;
}

const std::vector<ParamSpec>& mismatch_param_specs() {
  static const std::vector<ParamSpec> specs = {
      {"mass_scale", 1.0, 0.1, 10.0, "body mass and inertia relative to what the controller assumes, factor"},
      {"linear_damping", 0.0, 0.0, 100.0, "Box2D linear damping of each body (drag), 1/s"},
      {"angular_damping", 0.0, 0.0, 100.0, "Box2D angular damping of each body, 1/s"},
      {"delay_steps", 0.0, 0.0, 100.0, "forces and torques act this many physics steps late, whole steps"},
      {"position_noise", 0.0, 0.0, 0.5, "Gaussian noise on the position the controller reads, per axis, cells"},
      {"heading_noise", 0.0, 0.0, 0.5, "Gaussian noise on the heading the controller reads, rad"},
      {"force_limit_scale", 1.0, 0.1, 10.0,
       "actuator limit relative to the controller's saturation m*u_max*(1+force_margin), factor"},
  };
  return specs;
}

const std::vector<ParamSpec>& mismatch_spread_specs() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ParamSpec& s : mismatch_param_specs()) out.push_back(std::string(s.key) + ".spread");
    return out;
  }();
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> out;
    const auto& base = mismatch_param_specs();
    for (std::size_t k = 0; k < base.size(); ++k) {
      ParamSpec s = base[k];
      s.key = names[k].c_str();
      s.doc = "per-vehicle uniform draw [lo, hi]";
      out.push_back(s);
    }
    return out;
  }();
  return specs;
}

void check_mismatch(const ParamSet& params) {
  const auto& specs = mismatch_param_specs();
  for (int k = 0; k < kKeys; ++k) {
    const ParamSpec& spec = specs[k];
    const auto it = params.values.find(spec.key);
    const auto sp = params.values.find(std::string(spec.key) + ".spread");
    if (it != params.values.end() && sp != params.values.end()) {
      throw InputError(params.file, sp->second.line, sp->second.col,
                       std::string("give either '") + spec.key + "' or '" + spec.key + ".spread', not both");
    }
    if (it != params.values.end()) {
      const ParamSet::Entry& e = it->second;
      if (e.is_list) {
        for (std::size_t i = 0; i < e.list.size(); ++i)
          check_value(params, e, spec, e.list[i], std::string(spec.key) + "[" + std::to_string(i) + "]");
      } else {
        check_value(params, e, spec, e.value, spec.key);
      }
    }
    if (sp != params.values.end()) {
      const ParamSet::Entry& e = sp->second;
      const std::string what = std::string(spec.key) + ".spread";
      if (!e.is_list || e.list.size() != 2) {
        throw InputError(params.file, e.line, e.col, "'" + what + "' must be a list [lo, hi]");
      }
      check_value(params, e, spec, e.list[0], what + "[0]");
      check_value(params, e, spec, e.list[1], what + "[1]");
      if (e.list[0] > e.list[1]) throw InputError(params.file, e.line, e.col, "'" + what + "' needs lo <= hi");
    }
  }
}

double mismatch_max(const ParamSet& params, const std::string& key) {
  double out = 0.0;
  if (const auto it = params.values.find(key); it != params.values.end()) {
    const ParamSet::Entry& e = it->second;
    if (e.is_list) {
      for (double v : e.list) out = std::max(out, v);
    } else {
      out = std::max(out, e.value);
    }
  }
  if (const auto sp = params.values.find(key + ".spread"); sp != params.values.end() && sp->second.list.size() == 2)
    out = std::max(out, sp->second.list[1]);
  return out;
}

std::vector<Mismatch> resolve_mismatch(const ParamSet& params, int n, std::uint64_t seed) {
  check_mismatch(params);
  std::vector<Mismatch> out(static_cast<std::size_t>(std::max(n, 0)));
  Rng rng(seed ^ kSpreadSalt);
  const auto& specs = mismatch_param_specs();
  for (int k = 0; k < kKeys; ++k) {
    const ParamSpec& spec = specs[k];
    if (const auto it = params.values.find(spec.key); it != params.values.end()) {
      const ParamSet::Entry& e = it->second;
      for (int i = 0; i < n; ++i) set(out[i], k, e.is_list ? e.list[static_cast<std::size_t>(i) % e.list.size()] : e.value);
    }
    if (const auto sp = params.values.find(std::string(spec.key) + ".spread"); sp != params.values.end()) {
      const double lo = sp->second.list[0], hi = sp->second.list[1];
      for (int i = 0; i < n; ++i) {
        const double v = k == kDelay ? lo + static_cast<double>(rng.below(static_cast<std::uint64_t>(hi - lo) + 1))
                                     : lo + (hi - lo) * rng.uniform();
        set(out[i], k, v);
      }
    }
  }
  return out;
}

}  // namespace hw
