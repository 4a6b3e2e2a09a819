#include "core/config.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace twin {
namespace {

// yaml-cpp tags a plain scalar "?", a quoted one "!", one with an explicit tag (!!str 80) by that
// tag; a node made in code has none.
bool untagged(const YAML::Node& n) { return n.Tag() == "?" || n.Tag().empty(); }

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  // A file that is not YAML at all (a CSV given as a model) parses as one long scalar.
  if (n.IsScalar()) {
    if (n.Tag() == "!") return "the quoted text " + textForMessage(n.Scalar());
    if (!untagged(n)) return textForMessage(n.Scalar()) + " tagged " + n.Tag();
    return textForMessage(n.Scalar());
  }
  if (n.IsSequence()) return "a list";
  return "a map";
}

// A quoted scalar ("3", 'true') or one tagged as text (!!str 3) is text in YAML, though yaml-cpp
// would convert it: a number or a flag written as text is more likely a mistake than meant, so it
// is not taken as one. Nor is one under any other tag, whose meaning this reader does not know.
bool plainScalar(const YAML::Node& n) { return n.IsScalar() && untagged(n); }

std::string rangeText(double lo, double hi) {
  std::ostringstream s;
  s << std::setprecision(10) << "[" << lo << ", " << hi << "]";
  return s.str();
}

// A whole number as written in decimal: an integer (010 is ten, as in YAML 1.2, not yaml-cpp's
// octal eight; 0x10 and 0o10 are not decimal) or a number that is whole as written (1e5, 66000.0,
// 3.2e2: the digits the exponent leaves after the point are zeros; 1.0000000000000001 is not,
// though it is 1 as a double), within a signed 64-bit integer. Worked on the digits as text, so no
// rounding of a double enters.
std::optional<long long> wholeAsWritten(const std::string& text) {
  static const std::regex literal(R"(([+-]?)([0-9]*)(?:\.([0-9]*))?(?:[eE]([+-]?)([0-9]+))?)");
  std::smatch m;
  if (!std::regex_match(text, m, literal) || (m[2].length() == 0 && m[3].length() == 0)) return std::nullopt;
  const auto withoutLeadingZeros = [](std::string d) {
    d.erase(0, std::min(d.find_first_not_of('0'), d.size()));
    return d;
  };
  std::string digits = withoutLeadingZeros(m[2].str() + m[3].str());
  if (digits.empty()) return 0;  // zero, whatever its exponent
  // The exponent as written (1e+000005 is 1e5), capped far beyond where non-zero digits could
  // still be whole and within range: a longer one only fails the tests below.
  const std::string e = withoutLeadingZeros(m[5].str());
  const long long magnitude = e.size() > 6 ? 1'000'000 : (e.empty() ? 0 : std::stoll(e));
  const long long exponent = m[4].str() == "-" ? -magnitude : magnitude;
  const long long shift = exponent - static_cast<long long>(m[3].length());  // value = digits x 10^shift
  constexpr std::size_t kMaxDigits = 19;  // LLONG_MAX, 9223372036854775807, has 19
  if (shift < 0) {
    if (-shift > static_cast<long long>(digits.size())) return std::nullopt;  // below 1, not 0
    const std::size_t keep = digits.size() - static_cast<std::size_t>(-shift);
    if (digits.find_first_not_of('0', keep) != std::string::npos) return std::nullopt;  // a fraction
    digits.resize(keep);
  } else {
    if (static_cast<long long>(digits.size()) + shift > static_cast<long long>(kMaxDigits)) return std::nullopt;
    digits.append(static_cast<std::size_t>(shift), '0');
  }
  // Beyond the range, as text: 19 digits compare as numbers do.
  const std::string limit = m[1].str() == "-" ? "9223372036854775808" : "9223372036854775807";
  if (digits.size() > kMaxDigits || (digits.size() == kMaxDigits && digits > limit)) return std::nullopt;
  if (m[1].str() == "-") return digits == limit ? std::numeric_limits<long long>::min() : -std::stoll(digits);
  return std::stoll(digits);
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
  // A key written as a list or a map ([a, b]: 1, or "? [a]") names no setting; every reader of a
  // map's keys takes them as names.
  if (node_.IsMap())
    for (const auto& kv : node_)
      if (!kv.first.IsScalar())
        throw InputError(file_, path_, "expected each key to be a name, found " + describe(kv.first) + " as a key (line " +
                                           std::to_string(kv.first.Mark().line + 1) + ")");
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
  const std::optional<long long> v = plainScalar(n) ? wholeAsWritten(n.Scalar()) : std::nullopt;
  if (!v) fail(key, "expected an integer (decimal digits, or a whole number such as 1e5), found " + describe(n));
  if (*v < lo || *v > hi)
    fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " + std::to_string(*v));
  return *v;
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

std::vector<double> ConfigNode::vectorIn(const std::string& key, std::size_t length, std::vector<double> fallback,
                                         double lo, double hi) const {
  if (!has(key)) return fallback;
  const std::vector<double> v = vector(key, length);
  for (std::size_t i = 0; i < length; ++i)
    if (!(v[i] >= lo && v[i] <= hi))
      fail(key, "element " + std::to_string(i) + ": expected a number in " + rangeText(lo, hi) + ", found " +
                    node_[key][i].Scalar());  // as written
  return v;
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
