#pragma once
// Argument checks shared by the sensor benchmarks' command lines (twin_bench_camera, _gl_floor,
// _tactile): atoi would read "abc" as 0 and "2.5" as 2, so a number is taken only when all of it is
// a whole number in range.
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>

namespace twin::bench {

/// `text` as a whole number in [lo, hi] (decimal digits after an optional sign), or false.
inline bool parseWholeNumber(const std::string& text, long lo, long hi, long& out) {
  if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' || text[0] == '+')) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || v < lo || v > hi) return false;
  out = v;
  return true;
}

}  // namespace twin::bench
