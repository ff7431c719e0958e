#pragma once
// Command-line parsing shared by the tools: --help prints the help and exits
// 0; a bad or missing argument prints "<tool>: error: <what>", then the
// usage, and exits 2 (CLI11's own handler prints no usage for errors).
#include <CLI/CLI.hpp>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

namespace fmbd::tools {

/// A CLI11 check of a number in [lo, hi] (lo itself refused when `above`)
/// whose message reads as the tools' own: "--cut: expected a frequency >= 0
/// Hz, found -5". Unlike CLI::Range and CLI::PositiveNumber, NaN is refused.
inline CLI::Validator number_in(double lo, double hi, const std::string& what, bool above = false) {
  return CLI::Validator(
      [lo, hi, what, above](std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool low_ok = above ? v > lo : v >= lo;
        if (used != text.size() || !low_ok || !(v <= hi)) return "expected " + what + ", found " + text;
        return {};
      },
      "", "number_in");
}

/// number_in(lo, infinity): "--interval: expected a time >= 0 s, found -1".
inline CLI::Validator at_least(double lo, const std::string& what) {
  return number_in(lo, std::numeric_limits<double>::infinity(), what);
}

/// A number > 0 (infinity allowed; the scene's own checks bound times and counts).
inline CLI::Validator positive(const std::string& what) {
  return number_in(0, std::numeric_limits<double>::infinity(), what, /*above=*/true);
}

/// Parses argv; returns the exit status when the program should stop now.
inline std::optional<int> parse_or_usage(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n\n" << app.help();
    return 2;
  }
  return std::nullopt;
}

}  // namespace fmbd::tools
