// Test support: scratch folders and whole-file reads and writes.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace manifold::testing {

// A folder of its own for the running test: <tmp>/manifold_<prefix>_<pid>_<test name>, empty
// the first time the test asks for it (later calls in the same test return it as it is). Removed
// when the test passes; left behind when it fails (or always, with MANIFOLD_KEEP_TEST_DIRS set),
// for a look at what the test wrote.
std::filesystem::path FreshTestDir(std::string_view prefix);

// The whole file; "" when it cannot be read.
std::string ReadText(const std::filesystem::path& path);
// Writes (replaces) the file; returns the path.
std::filesystem::path WriteText(const std::filesystem::path& path, std::string_view text);

}  // namespace manifold::testing
