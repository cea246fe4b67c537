#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "eval_common.h"
#include "io/carmen_profile.h"

namespace manifold::app {

namespace {

struct Args {
  std::string trajectory, reference, format = "auto", reference_format = "auto";
  double max_time_diff_s = 0.1;
  double reference_time_offset_s = 0.0;
  bool align = false;
};

int Run(const Args& a) {
  auto est = LoadTrajectory(a.trajectory, a.format);
  if (!est.ok()) {
    spdlog::error("cannot read trajectory: {}", est.error().Message());
    return kExitBadInput;
  }
  auto ref = LoadTrajectory(a.reference, a.reference_format);
  if (!ref.ok()) {
    spdlog::error("cannot read reference: {}", ref.error().Message());
    return kExitBadInput;
  }
  // Poses are paired by time: stamps that cannot pair them are refused, not guessed at (the
  // replay's rule for a log's times, io::ClassifyTimes).
  for (const auto& [path, poses] : {std::pair{a.trajectory, &*est}, std::pair{a.reference, &*ref}}) {
    std::vector<double> stamps;
    for (const auto& p : *poses) stamps.push_back(p.timestamp_s);
    if (const io::TimeQuality q = io::ClassifyTimes(stamps); q != io::TimeQuality::kUsable) {
      spdlog::error("{}: cannot pair poses by time: the stamps are {}", path, io::ToString(q));
      return kExitBadInput;
    }
  }
  for (auto& p : *ref) p.timestamp_s += a.reference_time_offset_s;
  std::printf("trajectory %s (%zu poses)\nreference  %s (%zu poses)\n", a.trajectory.c_str(),
              est->size(), a.reference.c_str(), ref->size());
  const auto raw = evaluation::ComparePoses(*est, *ref, {a.max_time_diff_s, false});
  std::printf("reference poses matched %zu, unmatched %zu (no pose within %.3f s)\n", raw.matched,
              raw.unmatched, a.max_time_diff_s);
  if (raw.matched == 0) {
    spdlog::error("no reference pose matched the trajectory's timestamps (same time base?)");
    return kExitFailure;
  }
  PrintAgreement("as given", raw);
  if (a.align) {
    const auto aligned = evaluation::ComparePoses(*est, *ref, {a.max_time_diff_s, true});
    PrintAgreement("aligned", aligned);
    const auto& t = aligned.reference_T_estimate;
    std::printf("alignment reference_T_trajectory: x %.5f m, y %.5f m, yaw %.5f deg\n", t.x(),
                t.y(), t.theta() * 180.0 / 3.14159265358979323846);
  }
  return kExitOk;
}

void Add(CLI::App& sub, Args& a) {
         
         sub.add_option("--trajectory", a.trajectory, "TUM trajectory or CARMEN log")->required();
         sub.add_option("--reference", a.reference,
                        "reference poses: TUM, or a CARMEN log (its FLASER laser poses)")
             ->required();
         AddFormat(sub, "--trajectory-format", a.format);
         AddFormat(sub, "--reference-format", a.reference_format);
         sub.add_option("--max-time-diff", a.max_time_diff_s,
                        "largest stamp difference (s) when matching poses")
             ->check(CLI::NonNegativeNumber)
             ->capture_default_str();
         sub.add_option("--reference-time-offset", a.reference_time_offset_s,
                        "seconds added to the reference stamps before matching")
             ->capture_default_str();
         sub.add_flag("--align", a.align, "also report the ATE after a rigid SE(2) alignment");
}

}  // namespace

EvalCommand EvalPoses() { return {"poses", "Agreement (ATE) of a trajectory with reference poses", WithArgs(Add, Run)}; }

}  // namespace manifold::app
