#pragma once
// Checks for numeric command-line options, with messages that say what was expected. CLI11's own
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

}  // namespace twin::cli
