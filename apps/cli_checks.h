#pragma once
// Checks for command-line options, with messages that say what was expected. CLI11's own
// PositiveNumber and NonNegativeNumber are ranges up to DBL_MAX, which they print in full.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace twin::cli {

/// A finite number > 0.
inline CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v > 0))
          return "expected a positive number, got '" + text + "'";
        return {};
      },
      "POSITIVE");
}

/// A finite number >= 0.
inline CLI::Validator nonNegativeNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v >= 0))
          return "expected a number >= 0, got '" + text + "'";
        return {};
      },
      "NONNEGATIVE");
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
