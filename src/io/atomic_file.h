// Files are written atomically (ARCHITECTURE.md): the contents go to a temporary file beside
// the target, which is flushed and renamed over the target only when complete. A reader never
// sees a half-written file, and a failure leaves the old file (or none) in place.
#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

// Files read whole (YAML, images, CSV, g2o) are at most this large by default.
inline constexpr std::size_t kMaxReadFileBytes = std::size_t{256} << 20;
// YAML files (configs, worlds, map metadata) are at most this large.
inline constexpr std::size_t kMaxYamlFileBytes = std::size_t{16} << 20;

// Reads a whole file of at most max_bytes; a clear error naming the path when it cannot: not
// found, a directory, larger than max_bytes (also for endless devices such as /dev/zero).
Result<std::string> ReadFile(const std::string& path, std::size_t max_bytes = kMaxReadFileBytes);

// An Error naming `path` when it exists and is a directory (for the readers that take a file).
Status CheckNotADirectory(const std::string& path);

// Makes `dir` (and its parents) and checks a file can be written in it (a probe file, written and
// removed), so that a command fails before its work rather than after: "cannot create the output
// folder", "is not a folder", "cannot write in the output folder".
Status PrepareOutputFolder(const std::string& dir);

// A name (a robot's) made safe as a file name: characters outside [A-Za-z0-9_.-] become '_',
// "" becomes "robot", "." and ".." become "_". The simulator's truth files and the station's
// trajectories use it alike, so scoring pairs them by file name.
std::string SafeFileName(const std::string& name);

// Two names that make the same SafeFileName (equal names included): names[index] and the
// earlier names[earlier], both made `file`.
struct FileNameClash {
  std::size_t index = 0;
  std::size_t earlier = 0;
  std::string file;
};
// The first name whose SafeFileName an earlier name already makes; nothing when every name makes
// its own file. The station's mission config and the simulator's truth writer both check with it.
std::optional<FileNameClash> FindFileNameClash(const std::vector<std::string>& names);

}  // namespace manifold::io
