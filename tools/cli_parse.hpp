#pragma once
// Command-line parsing shared by the tools: --help prints the help and exits
// 0; a bad or missing argument prints "<tool>: error: <what>", then the
// usage, and exits 2 (CLI11's own handler prints no usage for errors).
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

namespace fmbd::tools {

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
