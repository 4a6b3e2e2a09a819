#include "core/config_overrides.h"

#include <regex>

namespace twin {
namespace {

std::vector<std::string> pathSegments(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

}  // namespace

ConfigOverride parseConfigOverride(const std::string& text, const std::string& option) {
  const std::size_t eq = text.find('=');
  const auto bad = [&](const std::string& why) {
    return InputError("command line", option,
                      "expected KEY=VALUE with KEY a dotted field path of the scenario (e.g. grasp.grasp_force_N=5), got " +
                          textForMessage(text) + ": " + why);
  };
  if (eq == std::string::npos) throw bad("no '='");
  ConfigOverride o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.value.empty()) throw bad("no value after '='");
  for (const std::string& part : pathSegments(o.key)) {
    if (part.empty()) throw bad("an empty field name in KEY");
    if (part.find('[') != std::string::npos)
      throw bad("a list's entries cannot be changed one by one; give the whole list, e.g. --set 'sensors.lights=[{direction: "
                "[0, 0, -1]}]'");
  }
  return o;
}

void applyConfigOverrides(YAML::Node& root, const std::vector<ConfigOverride>& overrides, const std::string& option) {
  for (const ConfigOverride& o : overrides) {
    const std::string where = option + " " + o.text();
    YAML::Node value;
    try {
      value = parseYamlText(o.value, where);
    } catch (const InputError& e) {
      throw InputError("command line", where, "the value is not YAML: " + e.problem());
    }
    const std::vector<std::string> parts = pathSegments(o.key);
    // A handle into root: reset() moves it down the tree, where assignment would overwrite the
    // node it refers to (yaml-cpp's Node has reference semantics).
    YAML::Node section = root;
    std::string path;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      path += (i ? "." : "") + parts[i];
      const YAML::Node next = section[parts[i]];
      if (next.IsDefined() && !next.IsNull() && !next.IsMap())
        throw InputError("command line", where, "'" + path + "' is a value in the scenario, not a section of fields");
      if (!next.IsDefined() || next.IsNull()) section[parts[i]] = YAML::Node(YAML::NodeType::Map);
      section.reset(section[parts[i]]);
    }
    section[parts.back()] = value;
  }
}

ConfigNode loadConfigWithOverrides(const std::string& path, const std::vector<ConfigOverride>& overrides,
                                   const std::string& option) {
  ConfigNode file = ConfigNode::loadFile(path);  // the file's own errors first, as without overrides
  if (overrides.empty()) return file;
  // Changed in place, not cloned: a clone loses the parser's marks, and every error about a field
  // of the file would then say "line 1".
  YAML::Node root = file.yaml();
  applyConfigOverrides(root, overrides, option);
  return ConfigNode(root, path, "");
}

InputError namingOverride(const InputError& e, const std::vector<ConfigOverride>& overrides, const std::string& option,
                          const std::string& scenario_file) {
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
    const std::string& f = e.field();
    // The field itself, one inside it (the override's value is a map), or a section on its path
    // (which the override may have made: --set name.x=1 turns the name into a map).
    const bool inside = f.rfind(o->key + ".", 0) == 0 || f.rfind(o->key + "[", 0) == 0;  // a map's field, a list's entry
    const bool on_path = o->key.rfind(f + ".", 0) == 0;
    if (f != o->key && !inside && !on_path) continue;
    // "(line 12)" or "(in 'grasp' at line 3)" would point into the file, where this value is not.
    static const std::regex file_line(R"( \((line \d+|in '[^']*' at line \d+)\)$)");
    return InputError("command line", option + " " + o->text(),
                      (f == o->key ? "" : "field '" + f + "': ") + std::regex_replace(e.problem(), file_line, ""));
  }
  // A field of the file, wrong only with the overrides (one checked against another): say so.
  if (overrides.empty() || e.file() != scenario_file) return e;
  std::string changes;
  for (const ConfigOverride& o : overrides) changes += (changes.empty() ? "" : ", ") + option + " " + o.text();
  return InputError(e.file(), e.field(), e.problem() + "; the scenario as changed by " + changes);
}

}  // namespace twin
