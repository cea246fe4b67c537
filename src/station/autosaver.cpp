#include "station/autosaver.h"

#include <spdlog/spdlog.h>

#include <chrono>

#include "io/atomic_file.h"
#include "station/mission_report.h"

namespace manifold::station {

Result<WrittenOutputs> WriteMissionOutputs(const std::string& dir, const OutputJob& job,
                                           const config::SlamConfig& slam) {
  auto output_graph = MakeOutputGraph(job.graph, job.tracks, slam, true);
  if (!output_graph) return output_graph.error();
  const slam::LoopClosureReport& loops = output_graph->loops;
  const MapOptions map{slam.map, slam.map_margin_m, "manifold mission",
                       slam.map_max_megapixels * 1e6};
  if (auto st = WriteMapAndGraph(dir, *output_graph->graph, output_graph->tracks, map); !st) {
    return st.error();
  }
  if (Status st = WriteTrajectories(dir, output_graph->tracks, false); !st) return st.error();
  HealthInputs health = job.health;
  health.components = output_graph->graph->components().size();
  health.closure_candidates = loops.candidates + loops.proximity_candidates;
  health.closures_accepted = loops.links + loops.proximity_links;
  WrittenOutputs written{loops, AssessHealth(health)};
  const std::string summary = job.summary + LoopClosureYaml(loops, health.components) +
                              HealthYaml(written.health);
  if (Status st = io::WriteFileAtomically(dir + "/summary.yaml", summary); !st) return st.error();
  return written;
}

Autosaver::Autosaver(std::string dir, config::SlamConfig slam)
    : dir_(std::move(dir)), slam_(std::move(slam)) {}

Autosaver::~Autosaver() { Join(); }

bool Autosaver::Start(OutputJob job) {
  if (busy_.load()) return false;  // the last one is still writing: skip this one
  Join();
  busy_ = true;
  ++started_;
  thread_ = std::thread([this, job = std::move(job)] {
    const auto t = std::chrono::steady_clock::now();
    if (job.graph->num_nodes() > 0) {
      if (auto st = WriteMissionOutputs(dir_, job, slam_); !st) {
        spdlog::warn("autosave: {}", st.error().Message());
      }
    }
    time_s_ = time_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    busy_ = false;
  });
  return true;
}

void Autosaver::Join() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace manifold::station
