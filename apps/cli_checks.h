#pragma once
// Checks for command-line options, with messages that say what was expected. CLI11's own
// PositiveNumber and NonNegativeNumber are ranges up to DBL_MAX, which they print in full.
#include <CLI/CLI.hpp>

#include <cmath>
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

/// A path that is not empty (an empty --dump or --out would silently mean "none" or ".").
inline CLI::Validator nonEmptyPath() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "expected a path, got an empty one" : ""; },
                        "PATH");
}

}  // namespace twin::cli
