// What the file-reading fuzz targets share: a per-process scratch folder (under TMPDIR, else
// /tmp) that each input is written into, since the readers under test take paths. The folder
// is made on first use and removed at exit. Fuzz-build only (tests/fuzz).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace manifold::fuzz {

// The scratch folder of this process, made on first use, removed at exit.
inline const std::filesystem::path& ScratchDir() {
  // On the heap and never freed: the exit handler below runs after static destructors would.
  static const std::filesystem::path* const dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* d = new std::filesystem::path(
        std::filesystem::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") /
        ("manifold-fuzz-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(ScratchDir(), ec);
    });
    return d;
  }();
  return *dir;
}

// Writes `bytes` to ScratchDir()/name (replacing it) and returns its path; aborts when the
// scratch folder cannot be written (the harness is broken, not the code under test).
inline std::string WriteScratch(const std::string& name, std::string_view bytes) {
  const std::string path = (ScratchDir() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) std::abort();
  return path;
}

}  // namespace manifold::fuzz
