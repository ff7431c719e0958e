#pragma once
// The study file of an example (examples/<name>/<file>.yaml) made runnable from
// the build tree at reduced size: each (pattern, replacement) applied in turn,
// each pattern required to match (so that a changed example is noticed), the
// example's relative paths ("../../") made absolute. Written to `to`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

inline std::filesystem::path example_study(const std::string& example, const std::filesystem::path& to,
                                           const std::vector<std::pair<std::string, std::string>>& changes) {
  const std::string source = FMBD_SOURCE_DIR;
  std::ifstream in(source + "/examples/" + example);
  std::stringstream text;
  text << in.rdbuf();
  std::string study = text.str();
  EXPECT_FALSE(study.empty()) << "no example " << example;
  for (const auto& [pattern, replacement] : changes) {
    const std::string changed = std::regex_replace(study, std::regex(pattern), replacement);
    EXPECT_NE(changed, study) << example << ": no longer holds " << pattern;
    study = changed;
  }
  study = std::regex_replace(study, std::regex(R"(\.\./\.\./)"), source + "/");
  std::ofstream(to) << study;
  return to;
}

// Runs a tool's command line, echoed to stderr; its exit status.
inline int run_command(const std::string& cmd) {
  std::cerr << "+ " << cmd << std::endl;
  return std::system(cmd.c_str());
}

// Runs mbsweep on `study` with the modal files in `modes`, its report into
// `out`; the report's JSON (`json_name`), null when mbsweep failed or wrote none.
inline nlohmann::json run_study(const std::filesystem::path& study, const std::string& modes,
                                const std::filesystem::path& out, const std::string& json_name) {
  const int status = run_command(std::string(MBSWEEP_EXE) + " " + study.string() + " -m " + modes + " -o " +
                                 out.string() + " --no-plot -q > /dev/null");
  EXPECT_EQ(status, 0) << "mbsweep " << study;
  std::ifstream f(out / json_name);
  if (status != 0 || !f) return nullptr;
  return nlohmann::json::parse(f);
}
