#pragma once
// Errors that reach a user. Every message names where the problem is (file, field) and what was
// expected, so that a bad scenario or URDF can be fixed without reading source code.
#include <sstream>
#include <stdexcept>
#include <string>

namespace twin {

/// Invalid user input: a scenario, URDF, catalog or data file. Thrown before any simulation runs.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(format(file, field, problem)), file_(file), field_(field), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& file, const std::string& field, const std::string& problem) {
    std::string where = file.empty() ? std::string("<input>") : file;
    if (!field.empty()) where += ": field '" + field + "'";
    return where + ": " + problem;
  }
  std::string file_;
  std::string field_;
  std::string problem_;
};

/// A number as a message shows what was found: six significant digits, so that 1e308 reads
/// "1e+308" and not the 309 digits of std::to_string.
inline std::string numberForMessage(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A text as a message quotes what was found: in quotes, and only its first 60 bytes (cut at a
/// UTF-8 character boundary) with its length after them, so that a whole CSV read as one YAML
/// scalar, or a 3 kB cell, still gives a one-line error.
inline std::string textForMessage(const std::string& text) {
  constexpr std::size_t kMaxQuoted = 60;
  if (text.size() <= kMaxQuoted) return "'" + text + "'";
  std::size_t cut = kMaxQuoted;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return "'" + text.substr(0, cut) + "...' (" + std::to_string(text.size()) + " characters)";
}

/// `e` with `file` named where it named none: code below the file readers (the grasp's IK, the
/// mesh generators, the physics world) knows the field but not the file the value came from, and
/// the command that loaded that file names it when the error reaches it.
inline InputError namingFile(const InputError& e, const std::string& file) {
  return e.file().empty() ? InputError(file, e.field(), e.problem()) : e;
}

/// A broken internal invariant (a bug, not a user mistake).
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

#define TWIN_DEMAND(cond, msg)                                                                      \
  do {                                                                                              \
    if (!(cond)) throw ::twin::InvariantError(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                                              ": " + #cond + ": " + (msg));                        \
  } while (0)

}  // namespace twin
