// `manifold eval landmarks --landmarks L --truth T`: victims and RFID tags against the
// simulator's truth (evaluation/landmark_score.h): RMS and largest error, found, missed, false.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "command.h"
#include "eval_common.h"
#include "evaluation/landmark_score.h"

namespace manifold::app {

namespace {

struct Args {
  std::string landmarks, truth;
  double match_radius_m = 2.0;
  bool victims_by_id = false;
};

std::string Ids(const std::vector<LandmarkId>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : " ") + std::to_string(id.id);
  return out.empty() ? "none" : out;
}

int Run(const Args& a) {
  evaluation::LandmarkScoreOptions o;
  o.match_radius_m = a.match_radius_m;
  o.match_victims_by_id = a.victims_by_id;
  const auto score = evaluation::ScoreLandmarkFiles(a.landmarks, a.truth, o);
  if (!score) {
    spdlog::error("{}", score.error().Message());
    return kExitBadInput;
  }
  std::printf("landmarks %s\ntruth     %s\n%s", a.landmarks.c_str(), a.truth.c_str(),
              evaluation::FormatLandmarkScore(*score).c_str());
  std::printf("victims missed: %s; false: %s\ntags missed: %s; false: %s\n",
              Ids(score->victims.missed_ids).c_str(), Ids(score->victims.false_ids).c_str(),
              Ids(score->tags.missed_ids).c_str(), Ids(score->tags.false_ids).c_str());
  return kExitOk;
}

void Add(CLI::App& sub, Args& a) {
  sub.add_option("--landmarks", a.landmarks,
                 "what the station reported: a judges' report folder (victims.txt + tags.csv), a "
                 "mission's output folder (its report/, else its landmarks.csv), a victims.txt, a "
                 "tags.csv or a landmarks.csv")
      ->required();
  sub.add_option(
         "--truth", a.truth,
         "the simulator's landmarks.csv (`manifold sim --truth-out DIR`: DIR/landmarks.csv)")
      ->required();
  sub.add_option("--match-radius", a.match_radius_m,
                 "victims are paired by position, closest first, within this distance (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_flag("--victims-by-id", a.victims_by_id,
               "pair victims by their id instead (VictRFID reports the truth's ids)");
  sub.footer(
      "RFID tags are paired by id. Found = pairs; missed = true landmarks without a pair; false =\n"
      "reported ones without a pair; RMS and max error over the pairs (the 2006 metric-quality\n"
      "measure). A source without tags (a victims.txt) shows every true tag missed.");
}

}  // namespace

EvalCommand EvalLandmarks() {
  return {"landmarks",
          "Victims and RFID tags against the simulator's truth (RMS, found, missed, false)",
          WithArgs(Add, Run)};
}

}  // namespace manifold::app
