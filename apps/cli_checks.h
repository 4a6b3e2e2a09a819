#pragma once
// Checks for command-line options, with messages that say what was expected. CLI11's own
// PositiveNumber and NonNegativeNumber are ranges up to DBL_MAX, which they print in full, and its
// Range lets NaN through (every comparison with it is false).
#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace twin::cli {

/// A finite number in [lo, hi], `unit` printed after the bounds. For physical options, whose
/// plausible range is narrower than "positive": a modulus of 1e308 Pa or a density of 1e-308 kg/m^3
/// passes a positivity check and then overflows the soft body's forces inside Bullet (a segfault
/// in its collision detection, found by fuzzing the command line), and a closing speed of
/// 1e-308 mm/s is a simulation that never ends.
inline CLI::Validator numberIn(double lo, double hi, const std::string& unit) {
  auto bound = [](double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%g", v);
    return std::string(s);
  };
  const std::string range = "[" + bound(lo) + ", " + bound(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v >= lo && v <= hi))
          return "expected a number in " + range + ", got '" + text + "'";
        return {};
      },
      "NUMBER in " + range);
}

/// A whole number in [lo, hi], written in decimal digits, or an error that says what was expected
/// (CLI11's Range says "Value abc not in range" and lets 2.5 through to a failed conversion). The
/// text is rewritten in plain decimal, so that CLI11's conversion (strtoll base 0) reads 010 as 10.
inline CLI::Validator integerIn(long lo, long hi, const std::string& expected) {
  return CLI::Validator(
      [lo, hi, expected](std::string& text) -> std::string {
        const std::size_t digits = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
        bool ok = text.size() > digits;
        for (std::size_t i = digits; ok && i < text.size(); ++i) ok = std::isdigit(static_cast<unsigned char>(text[i])) != 0;
        errno = 0;
        const long v = ok ? std::strtol(text.c_str(), nullptr, 10) : 0;
        if (!ok || errno == ERANGE || v < lo || v > hi) return "expected " + expected + ", got '" + text + "'";
        text = std::to_string(v);
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// A path that is not empty (an empty --dump or --out would silently mean "none" or ".").
inline CLI::Validator nonEmptyPath() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "expected a path, got an empty one" : ""; },
                        "PATH");
}

}  // namespace twin::cli
