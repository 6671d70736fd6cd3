// The golden case format shared by the diagnostics goldens (tests/dsl/golden_test.cpp) and the
// build-check goldens that link the physics (tests/checks/build_golden_test.cpp): a case file holds
// its files after lines `--- path` (the first file is the one loaded; without a `--- path` line the
// first file is named case.<kind> after its header).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hudsim::golden {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Splits a case into (path, text) files.
inline std::vector<std::pair<std::string, std::string>> split_case(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> files;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("--- ", 0) == 0) {
      files.emplace_back(line.substr(4), "");
      continue;
    }
    if (files.empty()) {
      // Without a `--- path` line the file is named after its header's kind: case.<kind>.
      std::string kind = "scenario";
      std::istringstream header(line);
      std::string word, version;
      if (!(header >> word >> version >> kind) || word != "hudsim") kind = "scenario";  // NOLINT
      files.emplace_back("case." + kind, "");
    }
    files.back().second += line + "\n";
  }
  return files;
}

// The error and warning codes a rendered diagnostics text holds ("E012", "W101", ...).
inline std::vector<std::string> codes_in(const std::string& rendered) {
  std::vector<std::string> codes;
  for (const char* tag : {"error[", "warning["})
    for (size_t p = rendered.find(tag); p != std::string::npos; p = rendered.find(tag, p + 1))
      codes.push_back(rendered.substr(p + std::string(tag).size(), 4));
  return codes;
}

}  // namespace hudsim::golden
