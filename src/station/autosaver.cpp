#include "station/autosaver.h"

#include <spdlog/spdlog.h>

#include <chrono>

#include "io/atomic_file.h"
#include "station/graph_report.h"
#include "station/mission_report.h"

namespace manifold::station {

Result<WrittenOutputs> WriteMissionOutputs(const std::string& dir, const OutputJob& job,
                                           const config::SlamConfig& slam,
                                           const BundleOptions& report,
                                           std::vector<std::string>* notes) {
  auto output_graph = MakeOutputGraph(job.graph, job.tracks, slam, true);
  if (!output_graph) return output_graph.error();
  const slam::LoopClosureReport& loops = output_graph->loops;
  const MapOptions map{slam.map, slam.map_margin_m, "manifold mission",
                       slam.map_max_megapixels * 1e6};
  const grid::OccupancyGrid grid = RenderMap(*output_graph->graph, map, output_graph->tracks);
  if (auto st = WriteMapAndGraph(
          dir, grid, *output_graph->graph, output_graph->tracks, map.title,
          PartsVictimLandmarks(*output_graph->graph, job.tracks, report.victim_parts));
      !st) {
    return st.error();
  }
  if (Status st = WriteTrajectories(dir, output_graph->tracks, false); !st) return st.error();
  HealthInputs health = job.health;
  health.components = output_graph->graph->components().size();
  health.closure_candidates = loops.candidates + loops.proximity_candidates;
  health.closures_accepted = loops.links + loops.proximity_links;
  WrittenOutputs written{loops, AssessHealth(health), output_graph->closures};
  const std::string summary = job.summary + LoopClosureYaml(loops, health.components) +
                              HealthYaml(written.health);
  if (Status st = io::WriteFileAtomically(dir + "/summary.yaml", summary); !st) return st.error();
  auto report_written =
      WriteGraphReport(dir + "/report", grid, *output_graph, job.tracks, job.info, report, notes);
  if (!report_written) return report_written.error().In("report");
  return written;
}

Autosaver::Autosaver(std::string dir, config::SlamConfig slam, BundleOptions report)
    : dir_(std::move(dir)), slam_(std::move(slam)), report_(std::move(report)) {}

Result<WrittenOutputs> Autosaver::Write(const OutputJob& job) {
  std::vector<std::string> notes;
  auto written = WriteMissionOutputs(dir_, job, slam_, report_, &notes);
  for (const std::string& n : notes) {
    if (logged_notes_.insert(n).second) spdlog::info("report: {}", n);
  }
  if (written) {
    std::lock_guard lock(closures_mu_);
    closures_ = written->closures;
  }
  return written;
}

Autosaver::~Autosaver() { Join(); }

bool Autosaver::Start(OutputJob job) {
  if (busy_.load()) return false;  // the last one is still writing: skip this one
  Join();
  busy_ = true;
  ++started_;
  thread_ = std::thread([this, job = std::move(job)] {
    const auto t = std::chrono::steady_clock::now();
    if (job.graph->num_nodes() > 0) {
      if (auto st = Write(job); !st) {
        spdlog::warn("autosave: {}", st.error().Message());
      }
    }
    time_s_ = time_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    busy_ = false;
  });
  return true;
}

std::vector<graph::Link> Autosaver::closures() const {
  std::lock_guard lock(closures_mu_);
  return closures_;
}

void Autosaver::Join() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace manifold::station
