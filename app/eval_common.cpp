#include "eval_common.h"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <variant>

#include "io/carmen_log.h"
#include "io/tum.h"

namespace manifold::app {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Result<std::vector<evaluation::TimedPose>> LoadTrajectory(const std::string& path,
                                                    const std::string& format) {
  const bool carmen = format == "carmen" ||
                      (format == "auto" && (EndsWith(path, ".log") || EndsWith(path, ".clf") ||
                                            EndsWith(path, ".gfs") || EndsWith(path, ".gz")));
  std::vector<evaluation::TimedPose> out;
  if (carmen) {
    auto log = io::ReadCarmenLog(path);
    if (!log.ok()) return log.error();
    for (const auto& w : log->warnings) spdlog::warn("{}:{}: {}", path, w.line_no, w.what);
    for (const auto& r : log->records) {
      if (const auto* l = std::get_if<io::LaserRecord>(&r)) {
        out.push_back({l->scan.timestamp_s, l->laser_pose});
      }
    }
    if (out.empty()) return Error{"no FLASER or ROBOTLASER1 scans in the log", path};
    return out;
  }
  auto tum = io::ReadTum(path);
  if (!tum.ok()) return tum.error();
  for (const auto& p : *tum) out.push_back({p.timestamp_s, p.pose});
  if (out.empty()) return Error{"no poses in the trajectory", path};
  return out;
}

void PrintAgreement(const std::string& label, const evaluation::PoseAgreement& r,
                    const std::string& suffix) {
  std::printf("%-10s ATE RMSE %.5f m, mean %.5f m, max %.5f m; rotation RMSE %.5f deg%s\n",
              label.c_str(), r.ate_rmse_m, r.ate_mean_m, r.ate_max_m, r.rot_rmse_deg,
              suffix.c_str());
}

void AddFormat(CLI::App& sub, const std::string& flag, std::string& value) {
  sub.add_option(flag, value, "tum, carmen or auto (by file name: .log .clf .gfs .gz = carmen)")
      ->check(CLI::IsMember({"auto", "tum", "carmen"}))
      ->capture_default_str();
}

}  // namespace manifold::app
