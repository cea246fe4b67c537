#include "evaluation/landmark_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "io/atomic_file.h"
#include "io/mission_report.h"

namespace manifold::evaluation {
namespace {

using Rows = std::vector<const io::LandmarkRow*>;

LandmarkId IdOf(const io::LandmarkRow* r) {
  return {r->type == "victim" ? LandmarkType::kVictim : LandmarkType::kRfid, r->id};
}

Rows OfType(const std::vector<io::LandmarkRow>& rows, const char* type) {
  Rows out;
  for (const auto& r : rows) {
    if (r.type == type) out.push_back(&r);
  }
  return out;
}

double Distance(const io::LandmarkRow* a, const io::LandmarkRow* b) {
  return (a->world_p - b->world_p).Norm();
}

std::vector<LandmarkPair> PairById(const Rows& est, const Rows& truth) {
  std::map<std::int64_t, const io::LandmarkRow*> by_id;
  for (const auto* t : truth) by_id.emplace(t->id, t);
  std::vector<LandmarkPair> pairs;
  for (const auto* e : est) {
    const auto it = by_id.find(e->id);
    if (it == by_id.end()) continue;
    pairs.push_back({IdOf(e), IdOf(it->second), Distance(e, it->second)});
    by_id.erase(it);  // a duplicate estimate of one id is false
  }
  return pairs;
}

std::vector<LandmarkPair> PairByPosition(const Rows& est, const Rows& truth, double radius_m) {
  struct Candidate {
    double d;
    std::size_t e, t;
  };
  std::vector<Candidate> candidates;
  for (std::size_t e = 0; e < est.size(); ++e) {
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const double d = Distance(est[e], truth[t]);
      if (d < radius_m) candidates.push_back({d, e, t});
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
  std::vector<bool> e_used(est.size()), t_used(truth.size());
  std::vector<LandmarkPair> pairs;
  for (const Candidate& c : candidates) {
    if (e_used[c.e] || t_used[c.t]) continue;
    e_used[c.e] = t_used[c.t] = true;
    pairs.push_back({IdOf(est[c.e]), IdOf(truth[c.t]), c.d});
  }
  return pairs;
}

// Everything in `all` whose id no pair names (on the given side).
std::vector<LandmarkId> Unpaired(const Rows& all, const std::vector<LandmarkPair>& pairs,
                                 bool estimate_side) {
  std::vector<LandmarkId> out;
  std::vector<LandmarkPair> left = pairs;
  for (const auto* r : all) {
    const auto it = std::find_if(left.begin(), left.end(), [&](const LandmarkPair& p) {
      return (estimate_side ? p.estimate : p.truth) == IdOf(r);
    });
    if (it == left.end()) {
      out.push_back(IdOf(r));
    } else {
      left.erase(it);  // each pair accounts for one row, even when ids repeat
    }
  }
  return out;
}

KindScore Score(const Rows& est, const Rows& truth, bool by_id, double radius_m) {
  KindScore s;
  s.truth = truth.size();
  s.estimates = est.size();
  s.pairs = by_id ? PairById(est, truth) : PairByPosition(est, truth, radius_m);
  s.found = s.pairs.size();
  s.missed_ids = Unpaired(truth, s.pairs, false);
  s.false_ids = Unpaired(est, s.pairs, true);
  s.missed = s.missed_ids.size();
  s.false_reports = s.false_ids.size();
  double sum = 0.0;
  for (const auto& p : s.pairs) {
    sum += p.error_m * p.error_m;
    s.max_m = std::max(s.max_m, p.error_m);
  }
  s.rms_m = s.pairs.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(s.pairs.size()));
  return s;
}

}  // namespace

LandmarkScore ScoreLandmarks(const std::vector<io::LandmarkRow>& estimates,
                             const std::vector<io::LandmarkRow>& truth,
                             const LandmarkScoreOptions& options) {
  LandmarkScore out;
  out.victims = Score(OfType(estimates, "victim"), OfType(truth, "victim"),
                      options.match_victims_by_id, options.match_radius_m);
  out.tags = Score(OfType(estimates, "rfid"), OfType(truth, "rfid"), true, options.match_radius_m);
  return out;
}

Result<std::vector<io::LandmarkRow>> ReadReportedLandmarks(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    if (fs::exists(p / "victims.txt")) {
      auto victims = ReadReportedLandmarks((p / "victims.txt").string());
      if (!victims || !fs::exists(p / "tags.csv")) return victims;
      auto tags = ReadReportedLandmarks((p / "tags.csv").string());
      if (!tags) return tags.error();
      victims->insert(victims->end(), tags->begin(), tags->end());
      return victims;
    }
    if (fs::exists(p / "report" / "victims.txt")) return ReadReportedLandmarks((p / "report").string());
    return io::ReadLandmarksCsv((p / "landmarks.csv").string());
  }
  const std::string name = p.filename().string();
  if (name == "victims.txt" || name == "tags.csv") {
    auto text = io::ReadFile(path);
    if (!text) return text.error();
    return name == "tags.csv" ? io::ParseTagsCsv(*text, path) : io::ParseVictimsTxt(*text, path);
  }
  return io::ReadLandmarksCsv(path);
}

Result<LandmarkScore> ScoreLandmarkFiles(const std::string& estimates,
                                         const std::string& truth_csv,
                                         const LandmarkScoreOptions& options) {
  auto est = ReadReportedLandmarks(estimates);
  if (!est) return est.error();
  auto truth = io::ReadLandmarksCsv(truth_csv);
  if (!truth) return truth.error();
  return ScoreLandmarks(*est, *truth, options);
}

std::string FormatLandmarkScore(const LandmarkScore& score) {
  std::string out = "kind      truth  reported  found  missed  false   rms_m   max_m\n";
  char buf[160];
  for (const auto& [name, s] :
       {std::pair{"victims", &score.victims}, std::pair{"tags", &score.tags}}) {
    // Errors over no pairs are no figures: "-", not 0.
    char rms[16] = "-", max[16] = "-";
    if (!s->pairs.empty()) {
      std::snprintf(rms, sizeof rms, "%.3f", s->rms_m);
      std::snprintf(max, sizeof max, "%.3f", s->max_m);
    }
    std::snprintf(buf, sizeof buf, "%-8s %6zu %9zu %6zu %7zu %6zu %7s %7s\n", name, s->truth,
                  s->estimates, s->found, s->missed, s->false_reports, rms, max);
    out += buf;
  }
  return out;
}

}  // namespace manifold::evaluation
