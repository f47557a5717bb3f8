#include "src/core/scenario_overrides.hpp"

#include <sstream>
#include <string>

#include "src/core/input_error.hpp"

namespace hw {
namespace {

/// Collects a node and all its descendants.
void collect(const YAML::Node& n, std::vector<YAML::Node>& out) {
  out.push_back(n);
  if (n.IsSequence()) {
    for (const auto& c : n) collect(c, out);
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      collect(it->first, out);
      collect(it->second, out);
    }
  }
}

/// Sets `o.key` in `root` to the parsed `o.value`; returns the value node.
YAML::Node apply_override(YAML::Node root, const Override& o) {
  std::vector<std::string> parts;
  std::stringstream ss(o.key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw InputError("--set", 0, 0, "empty component in key '" + o.key + "'");
    parts.push_back(p);
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set", 0, 0, "cannot parse value of '" + o.key + "': " + e.msg);
  }
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[parts[i]];
    if (!next.IsMap()) {
      // A scalar like `dynamics: box2d` can be refined by `--set dynamics.x=...`: not supported.
      throw InputError("--set", 0, 0, "'" + o.key + "': '" + parts[i] + "' is not a map");
    }
    node.reset(next);
  }
  node[parts.back()] = value;
  return value;
}

}  // namespace

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", 0, 0, "expected key=value, got '" + text + "'");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::vector<YAML::Node> apply_overrides(YAML::Node root, const std::vector<Override>& overrides) {
  std::vector<YAML::Node> from_cli;
  for (const Override& o : overrides) collect(apply_override(root, o), from_cli);
  return from_cli;
}

}  // namespace hw
