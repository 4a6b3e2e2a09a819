#pragma once
// Fields of a YAML configuration changed on the command line (`twin run SCENARIO --set
// grasp.grasp_force_N=5`): each override replaces or adds one field, named by its dotted path,
// before the file is read as usual, so that an overridden value is checked exactly as the same
// value written in the file would be. Errors about an overridden field name the override, not the
// file's line (the value did not come from the file).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/config.h"
#include "core/error.h"

namespace twin {

struct ConfigOverride {
  std::string key;    ///< dotted field path, e.g. "grasp.grasp_force_N"
  std::string value;  ///< YAML text: a scalar, or a flow list or map ("[0.06, 0.06, 0.06]")
  std::string text() const { return key + "=" + value; }
};

/// "KEY=VALUE" as typed after `option`; InputError naming the option when it is not of that form
/// (no '=', an empty key or value, an empty path segment as in "grasp..x").
ConfigOverride parseConfigOverride(const std::string& text, const std::string& option);

/// Applies the overrides in order to `root` (a later one wins). InputError naming the override
/// when a section on its path is a value in the file, or its value is not YAML.
void applyConfigOverrides(YAML::Node& root, const std::vector<ConfigOverride>& overrides, const std::string& option);

/// The file at `path` read as ConfigNode::loadFile does, with the overrides applied.
ConfigNode loadConfigWithOverrides(const std::string& path, const std::vector<ConfigOverride>& overrides,
                                   const std::string& option);

/// `e` named by the last override whose field it is about (the field, one inside it, or a section
/// on its path), with the file's line left out; when it is about another field of `scenario_file`,
/// `e` with the overrides in effect listed after its problem (the field may be wrong only against
/// one of them); else `e` itself.
InputError namingOverride(const InputError& e, const std::vector<ConfigOverride>& overrides, const std::string& option,
                          const std::string& scenario_file);

}  // namespace twin
