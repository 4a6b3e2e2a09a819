#pragma once
// Typed reading of YAML configuration with errors that name the file, the field (as a dotted
// path), the line, what was expected and what was found. Unknown keys are errors: a misspelt key
// silently falling back to a default is the most common way a simulation runs the wrong experiment.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace twin {

/// Parses YAML text into a raw node; a syntax error is an InputError naming `origin` and the line.
/// For readers that need the raw tree (key iteration, null checks) next to ConfigNode's typed access.
YAML::Node parseYamlText(const std::string& text, const std::string& origin);

class ConfigNode {
 public:
  /// Parses a YAML file; a syntax error or a missing file is an InputError naming the file.
  static ConfigNode loadFile(const std::string& path);
  /// Parses YAML text (for tests and embedded defaults); `origin` names it in errors.
  static ConfigNode loadString(const std::string& text, const std::string& origin);

  ConfigNode(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  bool isMap() const { return node_.IsMap(); }
  /// A required nested map.
  ConfigNode map(const std::string& key) const;
  /// An optional nested map (empty optional when absent).
  std::optional<ConfigNode> optionalMap(const std::string& key) const;
  /// Elements of a required sequence.
  std::vector<ConfigNode> sequence(const std::string& key) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  /// A number that must lie in [lo, hi]; the error states the range.
  double numberIn(const std::string& key, double lo, double hi) const;
  double numberIn(const std::string& key, double fallback, double lo, double hi) const;
  long long integer(const std::string& key, long long fallback, long long lo, long long hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<const char*> choices) const;
  /// A fixed-length list of numbers, e.g. a position [x, y, z].
  std::vector<double> vector(const std::string& key, std::size_t length) const;
  std::vector<double> vector(const std::string& key, std::size_t length, std::vector<double> fallback) const;
  /// A fixed-length list of numbers each in [lo, hi]; the error names the element and its value.
  std::vector<double> vectorIn(const std::string& key, std::size_t length, std::vector<double> fallback, double lo,
                               double hi) const;

  /// Rejects any key not in `allowed`, listing the allowed ones.
  void allowOnly(std::initializer_list<const char*> allowed) const;

  const std::string& file() const { return file_; }
  /// The YAML under this node (for a reader that edits a copy: core/config_overrides.h).
  const YAML::Node& yaml() const { return node_; }
  /// Dotted path of this node, e.g. "object.material".
  const std::string& path() const { return path_; }
  std::string fieldPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  /// Throws an InputError about `key` with this node's file and the key's line.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  YAML::Node required(const std::string& key) const;
  std::string lineOf(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace twin
