// Test helper: the protocol sample files in MANIFOLD_USARSIM_SAMPLES_DIR.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace manifold::usarsim::testing {

inline std::filesystem::path SamplesDir() { return MANIFOLD_USARSIM_SAMPLES_DIR; }

inline bool HaveSamples() { return std::filesystem::exists(SamplesDir() / "README.md"); }

// Non-empty lines that are not '#' comments, without line ends.
inline std::vector<std::string> SampleLines(const std::string& file) {
  std::vector<std::string> out;
  std::ifstream in(SamplesDir() / file, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line);
  }
  return out;
}

inline const std::vector<std::string>& UsarsimSampleFiles() {
  static const std::vector<std::string> files = {
      "udk-server-output-sample.txt", "nist-moast-quoted-messages-ut2004-era.txt",
      "client-quoted-messages.txt", "usargazebo-client-commands-sample.txt"};
  return files;
}

}  // namespace manifold::usarsim::testing
