#include "station/outputs.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "io/atomic_file.h"
#include "io/g2o.h"
#include "io/image_file.h"
#include "io/landmarks_csv.h"
#include "io/map_server.h"
#include "mapping/map_image.h"
#include "mapping/render.h"
#include "station/landmark_runs.h"
#include "station/team_mask.h"

namespace manifold::station {

namespace {

// Every observation with a node, by the landmark it is reported as (landmark_runs.h: the runs of
// one tag ID whose positions agree are one).
std::map<LandmarkId, std::vector<const graph::LandmarkObservation*>> ObservationsByReported(
    const graph::GraphData& data) {
  std::map<LandmarkId, std::pair<geometry::Point2, double>> sums;
  data.observations().ForEach([&](const graph::LandmarkObservation& o) {
    const graph::Node* node = data.FindNode(o.node);
    if (node == nullptr) return;
    auto& [sum, n] = sums[o.landmark];
    sum = sum + node->world_T_node * o.node_p_landmark;
    n += 1.0;
  });
  std::map<LandmarkId, geometry::Point2> means;
  for (const auto& [id, s] : sums) means[id] = s.first * (1.0 / s.second);
  const auto reported = MergeAgreeingRuns(means);
  std::map<LandmarkId, std::vector<const graph::LandmarkObservation*>> out;
  data.observations().ForEach([&](const graph::LandmarkObservation& o) {
    if (data.FindNode(o.node) != nullptr) out[reported.at(o.landmark)].push_back(&o);
  });
  return out;
}

}  // namespace

std::vector<LandmarkEstimate> EstimateLandmarks(const graph::GraphData& data) {
  auto by_id = ObservationsByReported(data);
  std::vector<LandmarkEstimate> out;
  out.reserve(by_id.size());
  for (auto& [id, observations] : by_id) {
    LandmarkEstimate e;
    e.id = ServerIdOf(id);
    e.run = RunOf(id);
    e.observations = observations.size();
    // A canonical order (live and replay add them in different orders): the sums, and the
    // info (victim name and status) of the last one with any.
    std::sort(observations.begin(), observations.end(), graph::ObservedBefore);
    for (const auto* o : observations) {
      if (!o->info.empty()) e.info = o->info;
    }
    std::vector<geometry::Point2> seen;
    for (const auto* o : observations) {
      seen.push_back(data.FindNode(o->node)->world_T_node * o->node_p_landmark);
    }
    geometry::Point2 sum;
    for (const auto& p : seen) sum = sum + p;
    e.world_p = sum * (1.0 / static_cast<double>(seen.size()));
    double sq = 0.0;
    for (const auto& p : seen) sq += (p - e.world_p).SquaredNorm();
    e.spread_m = std::sqrt(sq / static_cast<double>(seen.size()));
    out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const LandmarkEstimate& a, const LandmarkEstimate& b) {
                     return std::tie(a.id, a.run) < std::tie(b.id, b.run);
                   });
  return out;
}

std::string LandmarksCsv(const std::vector<LandmarkEstimate>& landmarks) {
  std::vector<io::LandmarkRow> rows;
  rows.reserve(landmarks.size());
  for (const auto& l : landmarks) {
    rows.push_back({ToString(l.id.type), l.id.id, l.world_p, l.observations, l.spread_m});
  }
  return io::FormatLandmarksCsv(rows, 3, true);
}

grid::OccupancyGrid RenderMap(const graph::GraphData& data, const MapOptions& options,
                              const std::vector<RobotTrajectory>& tracks) {
  std::vector<TeammatePositions> team;
  for (const auto& t : tracks) {
    if (!t.robot) continue;
    TeammatePositions tt{*t.robot, {}};
    tt.positions.reserve(t.poses.size());
    for (const auto& p : t.poses) tt.positions.push_back({p.timestamp_s, p.pose.translation()});
    team.push_back(std::move(tt));
  }
  std::vector<std::shared_ptr<const scan::LaserScan>> keep;  // masked copies, alive for the render
  std::vector<mapping::PosedScan> scans;
  scans.reserve(data.num_nodes());
  data.ForEachNode([&](const graph::Node& n) {
    if (!n.scan) return;
    auto s = MaskTeammates(n.scan, n.world_T_node, OthersAt(team, n.id.robot, n.timestamp_s));
    scans.push_back({n.world_T_node, s.get()});
    if (s != n.scan) keep.push_back(std::move(s));
  });
  grid::GridOptions g = options.grid;
  const grid::Bounds bounds = mapping::ScansBounds(scans, g, options.margin_m);
  g.resolution_m = mapping::ResolutionWithin(bounds, g.resolution_m, options.max_cells);
  // The resolution keeps the map within options.max_cells (map.max_megapixels, bounded by the
  // config): the grid may hold that many, so that FromBounds does not cut it to its own bound.
  if (options.max_cells > 0.0) {
    g.max_cells = std::max(g.max_cells, static_cast<std::size_t>(options.max_cells));
  }
  return mapping::RenderGrid(scans, bounds, g);
}

slam::LoopClosureOptions LoopClosureOptionsOf(const config::SlamConfig& config, bool shares_world_frame) {
  slam::LoopClosureOptions lc = config.loop_closure;
  lc.matcher = config.slam.matcher;
  lc.shares_world_frame = shares_world_frame;
  return lc;
}

slam::LoopClosureOptions OnlineLoopClosureOptionsOf(const config::SlamConfig& config,
                                                    bool shares_world_frame) {
  slam::LoopClosureOptions lc = LoopClosureOptionsOf(config, shares_world_frame);
  lc.proximity = lc.proximity && config.online_proximity;
  return lc;
}

Result<OutputGraph> MakeOutputGraph(const std::shared_ptr<const graph::GraphData>& snapshot,
                            const std::vector<AnchoredTrajectory>& tracks, const config::SlamConfig& config,
                            bool shares_world_frame) {
  OutputGraph out;
  out.graph = snapshot;
  if (config.close_loops) {
    auto closed = slam::CloseLoops(*snapshot, LoopClosureOptionsOf(config, shares_world_frame));
    if (!closed) return closed.error();
    out.graph = closed->graph;
    out.loops = closed->report;
    out.closures = closed->added_links;
  }
  for (const auto& t : tracks) {
    RobotTrajectory track{t.name, {}, t.robot};
    for (const auto& [time, pose] : slam::WorldTrajectory(t.entries, *out.graph)) {
      track.poses.push_back({time, pose});
    }
    if (!track.poses.empty()) out.tracks.push_back(std::move(track));
  }
  return out;
}

Result<double> WriteMapAndGraph(const std::string& dir, const graph::GraphData& data,
                                const std::vector<RobotTrajectory>& tracks,
                                const MapOptions& options) {
  return WriteMapAndGraph(dir, RenderMap(data, options, tracks), data, tracks, options.title);
}

Result<double> WriteMapAndGraph(const std::string& dir, const grid::OccupancyGrid& grid,
                                const graph::GraphData& data,
                                const std::vector<RobotTrajectory>& tracks,
                                const std::string& title,
                                const std::vector<LandmarkEstimate>& more_landmarks) {
  if (Status s = io::WriteMapServer(grid, dir + "/map"); !s) return s.error();
  mapping::Annotations annotations;
  annotations.title = title;
  for (const auto& t : tracks) {
    mapping::Trajectory traj{t.name, {}};
    traj.points_world.reserve(t.poses.size());
    for (const auto& p : t.poses) traj.points_world.push_back(p.pose.translation());
    annotations.trajectories.push_back(std::move(traj));
  }
  auto landmarks = EstimateLandmarks(data);
  landmarks.insert(landmarks.end(), more_landmarks.begin(), more_landmarks.end());
  for (const auto& l : landmarks) {
    const bool victim = l.id.type == LandmarkType::kVictim;
    std::string label = std::to_string(l.id.id);
    if (victim && !l.info.empty()) label = l.info.substr(0, l.info.find(' '));
    annotations.landmarks.push_back(
        {victim ? mapping::LandmarkKind::kVictim : mapping::LandmarkKind::kRfidTag, label,
         l.world_p});
  }
  const cv::Mat image = mapping::RenderAnnotated(grid, annotations);
  if (Status s = io::WritePng(image, dir + "/map.png"); !s) return s.error();
  if (Status s = io::WriteFileAtomically(dir + "/landmarks.csv", LandmarksCsv(landmarks)); !s) {
    return s.error();
  }
  if (Status s = io::WriteGraphG2o(dir + "/graph.g2o", data); !s) return s.error();
  return grid.resolution_m();
}

Status WriteTrajectories(const std::string& dir, const std::vector<RobotTrajectory>& tracks,
                         bool single_file) {
  for (const auto& track : tracks) {
    std::string path = dir;
    if (single_file && tracks.size() == 1) {
      path += "/trajectory.tum";
    } else {
      path += "/trajectories/";
      path += io::SafeFileName(track.name);
      path += ".tum";
    }
    if (Status st = WriteTrajectory(path, track); !st) return st;
  }
  return OkStatus();
}

Status WriteTrajectory(const std::string& path, const RobotTrajectory& track) {
  return io::WriteTum(path, track.poses);
}

}  // namespace manifold::station
