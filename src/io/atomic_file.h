// Files are written atomically (ARCHITECTURE.md): the contents go to a temporary file beside
// the target, which is flushed and renamed over the target only when complete. A reader never
// sees a half-written file, and a failure leaves the old file (or none) in place.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "common/result.h"

namespace manifold::io {

// Writes `contents` to `path` atomically; creates missing parent directories.
Status WriteFileAtomically(const std::string& path, std::string_view contents);

// Streaming form: Write() appends, Commit() publishes. Destroyed without Commit(), the
// temporary file is removed and the target is untouched.
class AtomicFile {
 public:
  static Result<AtomicFile> Open(const std::string& path);
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  AtomicFile(const AtomicFile&) = delete;
  ~AtomicFile();

  Status Write(std::string_view data);
  Status Commit();

 private:
  AtomicFile(std::string path, std::string temp_path, std::FILE* file);
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

// Reads a whole file; a clear error naming the path when it cannot.
Result<std::string> ReadFile(const std::string& path);

// A name (a robot's) made safe as a file name: characters outside [A-Za-z0-9_.-] become '_',
// "" becomes "robot", "." and ".." become "_". The simulator's truth files and the station's
// trajectories use it alike, so scoring pairs them by file name.
std::string SafeFileName(const std::string& name);

}  // namespace manifold::io
