#include "station/previous_outputs.h"

#include <filesystem>
#include <system_error>

#include "station/report_export.h"

namespace manifold::station {
namespace {

namespace fs = std::filesystem;

// A plain file (or a link) that may be removed; never a folder.
bool IsRemovableFile(const fs::path& p) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  return !ec && (fs::is_regular_file(st) || fs::is_symlink(st));
}

Status RemoveFile(const fs::path& p, std::size_t* removed) {
  if (!IsRemovableFile(p)) return OkStatus();
  std::error_code ec;
  if (!fs::remove(p, ec) || ec) {
    return Error{"cannot remove a previous output: " + (ec ? ec.message() : "not removed"),
                 p.string()};
  }
  ++*removed;
  return OkStatus();
}

// Removes `folder` when it is an empty folder (errors ignored: a folder left behind is harmless).
void RemoveIfEmpty(const fs::path& folder) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(folder, ec)) && fs::is_empty(folder, ec) && !ec) {
    fs::remove(folder, ec);
  }
}

Status ClearTrajectories(const fs::path& folder, std::size_t* removed) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(folder, ec))) return OkStatus();
  std::vector<fs::path> tums;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    if (e.path().extension() == ".tum") tums.push_back(e.path());
  }
  if (ec) return Error{"cannot list a previous output folder: " + ec.message(), folder.string()};
  for (const fs::path& p : tums) {
    if (Status s = RemoveFile(p, removed); !s) return s;
  }
  RemoveIfEmpty(folder);
  return OkStatus();
}

}  // namespace

std::vector<std::string> OutputFiles() {
  return {"map.pgm",       "map.yaml",     "map.png",       "graph.g2o",
          "landmarks.csv", "summary.yaml", "trajectory.tum"};
}

Result<std::size_t> ClearPreviousOutputs(const std::string& dir) {
  std::size_t removed = 0;
  const fs::path root(dir);
  for (const std::string& name : OutputFiles()) {
    if (Status s = RemoveFile(root / name, &removed); !s) return s.error();
  }
  if (Status s = ClearTrajectories(root / "trajectories", &removed); !s) return s.error();
  const fs::path report = root / "report";
  for (const std::string& name : ReportBundleFiles()) {
    if (Status s = RemoveFile(report / name, &removed); !s) return s.error();
  }
  RemoveIfEmpty(report);
  return removed;
}

std::string ClearedOutputsLine(const std::string& dir, std::size_t removed) {
  if (removed == 0) return "";
  return "replaced the previous outputs in " + dir + " (" + std::to_string(removed) +
         " files removed: the map, graph, landmarks, summary, trajectories and report that "
         "manifold wrote; other files are kept)";
}

}  // namespace manifold::station
