#include "io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace manifold::io {

namespace {

Error ErrnoError(const std::string& what, const std::string& path) {
  return Error{what + ": " + std::strerror(errno), path};
}

}  // namespace

AtomicFile::AtomicFile(std::string path, std::string temp_path, std::FILE* file)
    : path_(std::move(path)), temp_path_(std::move(temp_path)), file_(file) {}

AtomicFile::AtomicFile(AtomicFile&& o) noexcept
    : path_(std::move(o.path_)),
      temp_path_(std::move(o.temp_path_)),
      file_(o.file_),
      failed_(o.failed_) {
  o.file_ = nullptr;
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temp_path_.c_str());
  }
}

Result<AtomicFile> AtomicFile::Open(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path target(path);
  if (target.has_parent_path()) {
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) return Error{"cannot create directory: " + ec.message(), target.parent_path().string()};
  }
  std::string temp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) return ErrnoError("cannot open for writing", temp);
  return AtomicFile(path, std::move(temp), f);
}

Status AtomicFile::Write(std::string_view data) {
  if (file_ == nullptr) return Error{"write after commit", path_};
  if (std::fwrite(data.data(), 1, data.size(), file_) != data.size()) {
    failed_ = true;
    return ErrnoError("write failed", temp_path_);
  }
  return OkStatus();
}

Status AtomicFile::Commit() {
  if (file_ == nullptr) return Error{"commit twice", path_};
  const bool flushed = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !flushed || !closed) {
    std::remove(temp_path_.c_str());
    return ErrnoError("cannot finish writing", temp_path_);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const Error e = ErrnoError("cannot rename " + temp_path_ + " into place", path_);
    std::remove(temp_path_.c_str());
    return e;
  }
  return OkStatus();
}

Status WriteFileAtomically(const std::string& path, std::string_view contents) {
  auto file = AtomicFile::Open(path);
  if (!file) return file.error();
  if (auto s = file->Write(contents); !s) return s;
  return file->Commit();
}

Status PrepareOutputFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create the output folder: " + ec.message(), dir};
  if (!std::filesystem::is_directory(dir, ec)) return Error{"is not a folder", dir};
  const std::string probe = dir + "/.manifold-write-test-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (f == nullptr) return ErrnoError("cannot write in the output folder", dir);
  std::fclose(f);
  std::filesystem::remove(probe, ec);
  return OkStatus();
}

Status CheckNotADirectory(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error{"is a directory, not a file", path};
  return OkStatus();
}

Result<std::string> ReadFile(const std::string& path, std::size_t max_bytes) {
  if (Status st = CheckNotADirectory(path); !st) return st.error();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);  // a regular file's size
  if (!ec && size > max_bytes) {
    return Error{"larger than " + std::to_string(max_bytes) + " bytes; not read", path};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return ErrnoError("cannot open", path);
  // Read in chunks up to the bound (a device like /dev/zero never ends, and its size is 0).
  std::string out;
  constexpr std::size_t kChunk = 1 << 16;
  while (in) {
    const std::size_t old = out.size();
    out.resize(old + kChunk);
    in.read(out.data() + old, static_cast<std::streamsize>(kChunk));
    out.resize(old + static_cast<std::size_t>(in.gcount()));
    if (out.size() > max_bytes) {
      return Error{"larger than " + std::to_string(max_bytes) + " bytes; not read", path};
    }
  }
  if (in.bad()) return ErrnoError("read failed", path);
  return out;
}

std::string SafeFileName(const std::string& name) {
  std::string safe = name.empty() ? std::string("robot") : name;
  for (char& c : safe) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) c = '_';
  }
  if (safe == "." || safe == "..") safe = "_";
  return safe;
}

std::optional<FileNameClash> FindFileNameClash(const std::vector<std::string>& names) {
  std::map<std::string, std::size_t> files;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string file = SafeFileName(names[i]);
    const auto [it, fresh] = files.emplace(file, i);
    if (!fresh) return FileNameClash{i, it->second, std::move(file)};
  }
  return std::nullopt;
}

}  // namespace manifold::io
