#pragma once
// Command-line parsing shared by the tools: --help prints the help and exits
// 0; a bad or missing argument prints "<tool>: error: <what>", then the
// usage, and exits 2 (CLI11's own handler prints no usage for errors).
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

namespace fmbd::tools {

/// A CLI11 check of a number >= lo whose message reads as the tools' own:
/// "--cut: expected a frequency >= 0 Hz, found -5".
inline CLI::Validator at_least(double lo, const std::string& what) {
  return CLI::Validator(
      [lo, what](std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !(v >= lo)) return "expected " + what + ", found " + text;
        return {};
      },
      "", "at_least");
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
