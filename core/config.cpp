#include "core/config.h"

#include <cmath>
#include <iomanip>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace twin {
namespace {

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  // A file that is not YAML at all (a CSV given as a model) parses as one long scalar.
  if (n.IsScalar()) return n.Tag() == "!" ? "the quoted text " + textForMessage(n.Scalar()) : textForMessage(n.Scalar());
  if (n.IsSequence()) return "a list";
  return "a map";
}

// A quoted scalar ("3", 'true') is text in YAML, though yaml-cpp would convert it: a number or a
// flag written as text is more likely a mistake than meant, so it is not taken as one. yaml-cpp
// tags a quoted scalar "!" and a plain one "?".
bool plainScalar(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

std::string rangeText(double lo, double hi) {
  std::ostringstream s;
  s << std::setprecision(10) << "[" << lo << ", " << hi << "]";
  return s.str();
}

}  // namespace

ConfigNode ConfigNode::loadFile(const std::string& path) {
  const std::string text = readTextFile(path, "a YAML file");
  try {
    YAML::Node root = YAML::Load(text);
    // An empty file would run on built-in defaults alone, which is never what was meant.
    if (root.IsNull()) throw InputError(path, "", "holds no settings (empty, or comments only); expected a map of settings");
    return ConfigNode(root, path, "");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

YAML::Node parseYamlText(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, "", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& origin) {
  return ConfigNode(parseYamlText(text, origin), origin, "");
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap() && !(node_.IsNull() && path_.empty()))
    throw InputError(file_, path_, "expected a map of settings, found " + describe(node_));
}

void ConfigNode::fail(const std::string& key, const std::string& problem) const {
  throw InputError(file_, fieldPath(key), problem + lineOf(key));
}

std::string ConfigNode::lineOf(const std::string& key) const {
  if (node_.IsMap() && node_[key].IsDefined()) {
    // The key's own line: a null value's mark is where the parser met the next token.
    for (const auto& kv : node_)
      if (kv.first.as<std::string>() == key && kv.first.Mark().line >= 0)
        return " (line " + std::to_string(kv.first.Mark().line + 1) + ")";
    const auto mark = node_[key].Mark();
    if (mark.line >= 0) return " (line " + std::to_string(mark.line + 1) + ")";
  }
  // A key that is not there: where the map that should hold it is.
  if (node_.IsMap() && !path_.empty() && node_.Mark().line >= 0)
    return " (in '" + path_ + "' at line " + std::to_string(node_.Mark().line + 1) + ")";
  return "";
}

bool ConfigNode::has(const std::string& key) const {
  if (!node_.IsMap() || !node_[key].IsDefined()) return false;
  // `key:` with nothing after it (or `~`) is null in YAML: almost always a value forgotten, which
  // would otherwise silently take the default.
  if (node_[key].IsNull()) fail(key, "has no value; give one, or remove the key for the default");
  return true;
}

YAML::Node ConfigNode::required(const std::string& key) const {
  if (!has(key)) fail(key, "is required but missing");
  return node_[key];
}

ConfigNode ConfigNode::map(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsMap()) fail(key, "expected a map, found " + describe(n));
  return ConfigNode(n, file_, fieldPath(key));
}

std::optional<ConfigNode> ConfigNode::optionalMap(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return map(key);
}

std::vector<ConfigNode> ConfigNode::sequence(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list, found " + describe(n));
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "element " + std::to_string(i) + ": expected a map, found " + describe(n[i]));
    out.emplace_back(n[i], file_, fieldPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

double ConfigNode::number(const std::string& key) const {
  const YAML::Node n = required(key);
  double v = 0;
  if (!plainScalar(n) || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    fail(key, "expected a finite number, found " + describe(n));
  return v;
}

double ConfigNode::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

double ConfigNode::numberIn(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << "expected a number in " << rangeText(lo, hi) << ", found " << node_[key].Scalar();  // as written
    fail(key, s.str());
  }
  return v;
}

double ConfigNode::numberIn(const std::string& key, double fallback, double lo, double hi) const {
  return has(key) ? numberIn(key, lo, hi) : fallback;
}

long long ConfigNode::integer(const std::string& key, long long fallback, long long lo, long long hi) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  long long v = 0;
  double d = 0;
  // A whole number written as a number (1e5, 66000.0) is that whole number: YAML calls it a float,
  // a user does not. Only as written, with no fraction digit other than 0 (1.0000000000000001 is
  // 1 as a double, and not a whole number), and within 2^53, where a double holds each one exactly.
  constexpr double kExactDouble = 9007199254740992.0;
  static const std::regex whole_as_number(R"([+-]?[0-9]+(\.0*)?([eE]\+?[0-9]+)?)");
  if (!plainScalar(n)) fail(key, "expected an integer, found " + describe(n));
  if (!YAML::convert<long long>::decode(n, v)) {
    if (!std::regex_match(n.Scalar(), whole_as_number) || !YAML::convert<double>::decode(n, d) ||
        !(std::abs(d) <= kExactDouble) || d != std::floor(d))
      fail(key, "expected an integer, found " + describe(n));
    v = static_cast<long long>(d);
  }
  if (v < lo || v > hi) fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " + std::to_string(v));
  return v;
}

bool ConfigNode::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  // YAML 1.2's core schema: true or false (and their capitalised spellings). yaml-cpp's 1.1 rules
  // also took yes, no, on, off, y and n, which read as text elsewhere ('no' a country, 'y' an axis).
  if (plainScalar(n)) {
    const std::string& t = n.Scalar();
    if (t == "true" || t == "True" || t == "TRUE") return true;
    if (t == "false" || t == "False" || t == "FALSE") return false;
  }
  fail(key, "expected true or false, found " + describe(n));
}

std::string ConfigNode::text(const std::string& key) const {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected a string, found " + describe(n));
  return n.Scalar();
}

std::string ConfigNode::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string ConfigNode::choice(const std::string& key, const std::string& fallback,
                               std::initializer_list<const char*> choices) const {
  const std::string v = text(key, fallback);
  std::string list;
  for (const char* c : choices) {
    if (v == c) return v;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  fail(key, "expected one of {" + list + "}, found " + textForMessage(v));
}

std::vector<double> ConfigNode::vector(const std::string& key, std::size_t length) const {
  const YAML::Node n = required(key);
  if (!n.IsSequence() || n.size() != length)
    fail(key, "expected a list of " + std::to_string(length) + " numbers, found " +
                  (n.IsSequence() ? "a list of " + std::to_string(n.size()) : describe(n)));
  std::vector<double> out(length);
  for (std::size_t i = 0; i < length; ++i) {
    if (!plainScalar(n[i]) || !YAML::convert<double>::decode(n[i], out[i]) || !std::isfinite(out[i]))
      fail(key, "element " + std::to_string(i) + ": expected a finite number, found " + describe(n[i]));
  }
  return out;
}

std::vector<double> ConfigNode::vector(const std::string& key, std::size_t length, std::vector<double> fallback) const {
  return has(key) ? vector(key, length) : fallback;
}

void ConfigNode::allowOnly(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    // YAML forbids a key twice in one map, but yaml-cpp keeps both and reads the first: a user
    // who edits a value further down would silently get the old one.
    if (!seen.insert(key).second)
      throw InputError(file_, fieldPath(key), "is given twice in the same map (line " + std::to_string(kv.first.Mark().line + 1) +
                                                  " repeats it); keep one");
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || key == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) fail(key, "unknown key; allowed keys here are {" + list + "}");
  }
}

}  // namespace twin
