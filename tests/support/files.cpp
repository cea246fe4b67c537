#include "files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace manifold::testing {

namespace fs = std::filesystem;

fs::path FreshTestDir(std::string_view prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info != nullptr ? info->name() : "none";
  for (char& c : name) {
    if (c == '/') c = '_';  // parameterised test names
  }
  const fs::path dir = fs::temp_directory_path() /
                       ("manifold_" + std::string(prefix) + "_" + std::to_string(::getpid()) +
                        "_" + name);
  // Emptied the first time the running test asks for it; the same folder afterwards.
  static std::string last;
  if (dir.string() != last) {
    fs::remove_all(dir);
    last = dir.string();
  }
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path WriteText(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return path;
}

}  // namespace manifold::testing
