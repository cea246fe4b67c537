#include "files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace manifold::testing {

namespace fs = std::filesystem;

namespace {

// Removes the running test's folder when the test passed, so that repeated runs do not fill the
// temporary folder; a failed test keeps it for a look, and so does every test when
// MANIFOLD_KEEP_TEST_DIRS is set.
class RemoveWhenPassed : public ::testing::EmptyTestEventListener {
 public:
  void Track(const fs::path& dir) { dir_ = dir; }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (dir_.empty()) return;
    if (info.result() != nullptr && info.result()->Passed() &&
        std::getenv("MANIFOLD_KEEP_TEST_DIRS") == nullptr) {
      std::error_code ignored;
      fs::remove_all(dir_, ignored);
    }
    dir_.clear();
  }

 private:
  fs::path dir_;
};

RemoveWhenPassed& Cleaner() {
  // Owned by gtest once appended; appended on the first call, outside any event.
  static RemoveWhenPassed* cleaner = [] {
    auto* c = new RemoveWhenPassed;
    ::testing::UnitTest::GetInstance()->listeners().Append(c);
    return c;
  }();
  return *cleaner;
}

}  // namespace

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
  Cleaner().Track(dir);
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
