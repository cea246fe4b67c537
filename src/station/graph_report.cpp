#include "station/graph_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "common/text.h"
#include "mapping/victim_merge.h"
#include "station/landmark_runs.h"

namespace manifold::station {
namespace {

using geometry::Point2;

struct Seen {
  double time_s = 0.0;
  std::string robot;
  Point2 world_p;
  std::string info;
};

Point2 Mean(const std::vector<Seen>& seen) {
  Point2 sum{0.0, 0.0};
  for (const Seen& s : seen) sum = sum + s.world_p;
  return sum * (1.0 / static_cast<double>(seen.size()));
}

// Every observation of every landmark at its node's pose in `graph`, in the order added.
std::map<LandmarkId, std::vector<Seen>> SeenLandmarks(const graph::GraphData& graph,
                                                      const std::map<RobotId, std::string>& names) {
  std::map<LandmarkId, std::vector<Seen>> out;
  graph.observations().ForEach([&](const graph::LandmarkObservation& o) {
    const graph::Node* node = graph.FindNode(o.node);
    if (node == nullptr) return;
    const auto name = names.find(o.node.robot);
    out[o.landmark].push_back({o.timestamp_s,
                               name != names.end() ? name->second : ToString(o.node.robot),
                               node->world_T_node * o.node_p_landmark, o.info});
  });
  // The runs of one tag ID that agree are one tag (landmark_runs.h).
  std::map<LandmarkId, Point2> means;
  for (const auto& [id, seen] : out) means[id] = Mean(seen);
  const auto as = MergeAgreeingRuns(means);
  std::map<LandmarkId, std::vector<Seen>> reported;
  for (auto& [id, seen] : out) {
    auto& into = reported[as.at(id)];
    into.insert(into.end(), seen.begin(), seen.end());
  }
  return reported;
}

mapping::VictimEstimate VictimOf(std::int64_t id, const std::vector<Seen>& seen) {
  mapping::VictimEstimate v;
  v.id = id;
  v.method = "VictRFID";
  v.world_p = Mean(seen);
  for (const Seen& s : seen) {
    v.sightings.push_back({s.time_s, s.robot, s.world_p});
    if (!s.info.empty()) std::tie(v.name, v.status) = VictimNameAndStatus(s.info);
  }
  return v;
}

struct Release {
  std::string robot;
  double time_s = 0.0;
  Point2 world_p;
};

std::vector<Release> ReleasesOf(const graph::GraphData& graph,
                                const std::vector<AnchoredTrajectory>& tracks) {
  std::vector<Release> out;
  for (const auto& t : tracks) {
    for (const auto& [time, pose] : slam::WorldTrajectory(t.report.tag_releases, graph)) {
      out.push_back({t.name, time, pose.translation()});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Release& a, const Release& b) { return a.time_s < b.time_s; });
  return out;
}

// The first time `robot` saw the tag, if it did.
std::optional<double> FirstSeenBy(const std::vector<Seen>& seen, const std::string& robot) {
  std::optional<double> first;
  for (const Seen& s : seen) {
    if (s.robot == robot && (!first || s.time_s < *first)) first = s.time_s;
  }
  return first;
}

// Pairs each release with the nearest tag its robot first saw just after it (graph_report.h).
// `keys`: the landmark of each tag in `seen`.
void PairDrops(const std::map<LandmarkId, std::vector<Seen>>& seen,
               const std::vector<Release>& releases, std::vector<mapping::TagEstimate>& tags,
               const std::vector<LandmarkId>& keys) {
  std::set<const mapping::TagEstimate*> paired;
  for (const Release& r : releases) {
    mapping::TagEstimate* best = nullptr;
    double best_d = kDropPairRadiusM;
    for (std::size_t i = 0; i < tags.size(); ++i) {
      mapping::TagEstimate& tag = tags[i];
      if (paired.count(&tag) > 0) continue;
      const auto first = FirstSeenBy(seen.at(keys[i]), r.robot);
      if (!first || *first < r.time_s - 0.5 || *first > r.time_s + kDropPairWindowS) continue;
      const double d = (tag.world_p - r.world_p).Norm();
      if (d < best_d) {
        best_d = d;
        best = &tag;
      }
    }
    if (best == nullptr) continue;
    paired.insert(best);
    best->dropped_by = r.robot;
    best->dropped_at_world = r.world_p;
    best->dropped_time_s = r.time_s;
  }
}

// Every VictSensor part of every robot at its report's pose in `graph`.
std::vector<slam::VictimPartSighting> PartSightings(const graph::GraphData& graph,
                                                    const std::vector<AnchoredTrajectory>& tracks) {
  std::vector<slam::VictimPartSighting> out;
  for (const auto& t : tracks) {
    for (const VictimPartEntry& e : t.report.victim_parts) {
      const graph::Node* node = graph.FindNode(e.at.node);
      if (node == nullptr) continue;
      out.push_back({e.part_name, e.robot_p_part, e.at.timestamp_s, t.name,
                     node->world_T_node * e.at.node_T_robot});
    }
  }
  return out;
}

// A victim clustered from parts (graph_report.h): one sighting per report that saw it, at the
// mean of that report's parts in the cluster.
mapping::VictimEstimate PartsVictimOf(const slam::PartsVictim& v, std::int64_t id,
                                      const std::vector<slam::VictimPartSighting>& parts) {
  mapping::VictimEstimate out;
  out.id = id;
  out.method = "VictSensor";
  out.world_p = v.world_p;
  std::map<std::pair<double, std::string>, std::pair<Point2, int>> by_report;
  for (std::size_t i : v.sightings) {
    const auto& p = parts[i];
    auto& [sum, n] = by_report[{p.time_s, p.robot}];
    sum = sum + p.world_T_robot * p.robot_p_part;
    ++n;
  }
  for (const auto& [key, sum_n] : by_report) {
    out.sightings.push_back({key.first, key.second, sum_n.first * (1.0 / sum_n.second)});
  }
  return out;
}

// The largest victim id of the graph's observations (0 without any).
std::int64_t LastVictimId(const graph::GraphData& graph) {
  std::int64_t last = 0;
  graph.observations().ForEach([&](const graph::LandmarkObservation& o) {
    if (o.landmark.type == LandmarkType::kVictim && graph.FindNode(o.node) != nullptr) {
      last = std::max(last, o.landmark.id);
    }
  });
  return last;
}

std::string Num(double v, int decimals) { return FixedDecimals(v, decimals); }

// The sweep of one robot, its view completed from the default; a note when it was.
VictimSensorSweep SweepOf(const graph::GraphData& graph, const AnchoredTrajectory& t,
                          const mapping::VictimSensorView& default_view,
                          std::vector<std::string>& notes) {
  VictimSensorSweep sweep{default_view, {}};
  for (const auto& [time, pose] : slam::WorldTrajectory(t.report.victim_sensor, graph)) {
    sweep.world_T_robot.push_back(pose);
  }
  const VictimSensorSettings& s = t.report.victim_sensor_settings;
  if (s.range_m) sweep.view.range_m = *s.range_m;
  if (s.fov_rad) sweep.view.fov_rad = *s.fov_rad;
  if (s.robot_T_sensor) sweep.view.robot_T_sensor = *s.robot_T_sensor;
  if (!sweep.world_T_robot.empty() && !(s.range_m && s.fov_rad && s.robot_T_sensor)) {
    notes.push_back(t.name + ": the server did not describe its victim sensor (no CONF/GEO " +
                    "reply), the cleared area takes the defaults where it did not: range " +
                    Num(sweep.view.range_m, 2) + " m, field of view " + Num(sweep.view.fov_rad, 4) +
                    " rad, mount (" + Num(sweep.view.robot_T_sensor.x(), 3) + ", " +
                    Num(sweep.view.robot_T_sensor.y(), 3) + ")");
  }
  return sweep;
}

}  // namespace

std::vector<mapping::VictimEstimate> PartsVictims(const graph::GraphData& graph,
                                                  const std::vector<AnchoredTrajectory>& tracks,
                                                  const slam::VictimPartsOptions& options) {
  std::vector<mapping::VictimEstimate> out;
  const auto parts = PartSightings(graph, tracks);
  if (parts.empty()) return out;
  const std::int64_t last = LastVictimId(graph);
  for (const slam::PartsVictim& v : slam::ClusterVictimParts(parts, options)) {
    out.push_back(PartsVictimOf(v, last + v.number, parts));
  }
  return out;
}

std::vector<LandmarkEstimate> PartsVictimLandmarks(const graph::GraphData& graph,
                                                   const std::vector<AnchoredTrajectory>& tracks,
                                                   const slam::VictimPartsOptions& options) {
  std::vector<LandmarkEstimate> out;
  for (const mapping::VictimEstimate& v : PartsVictims(graph, tracks, options)) {
    LandmarkEstimate l;
    l.id = {LandmarkType::kVictim, v.id};
    l.world_p = v.world_p;
    l.observations = v.sightings.size();
    l.spread_m = mapping::SightingSpread(v);
    out.push_back(l);
  }
  return out;
}

std::pair<std::string, std::string> VictimNameAndStatus(const std::string& info) {
  const std::size_t space = info.find(' ');
  if (space == std::string::npos) return {info, ""};
  return {info.substr(0, space), info.substr(space + 1)};
}

GraphReport MakeGraphReport(const graph::GraphData& graph,
                            const std::vector<RobotTrajectory>& world_tracks,
                            const std::vector<AnchoredTrajectory>& tracks,
                            const mapping::MissionInfo& info,
                            const mapping::VictimSensorView& default_view,
                            const slam::VictimPartsOptions& victim_parts) {
  GraphReport out;
  out.input.info = info;
  for (const RobotTrajectory& t : world_tracks) {
    mapping::RobotPath path{t.name, {}};
    for (const auto& p : t.poses) path.poses.push_back({p.timestamp_s, p.pose});
    out.input.paths.push_back(std::move(path));
  }
  std::map<RobotId, std::string> names;
  for (const auto& t : tracks) names[t.robot] = t.name;
  const auto seen = SeenLandmarks(graph, names);
  std::vector<LandmarkId> tag_keys;
  for (const auto& [id, s] : seen) {
    if (id.type == LandmarkType::kVictim) {
      out.input.victims.push_back(VictimOf(id.id, s));
    } else {
      out.input.tags.push_back(
          {ServerIdOf(id).id, Mean(s), s.size(), "", std::nullopt, std::nullopt});
      tag_keys.push_back(id);
    }
  }
  for (auto& v : PartsVictims(graph, tracks, victim_parts)) {
    out.input.victims.push_back(std::move(v));
  }
  PairDrops(seen, ReleasesOf(graph, tracks), out.input.tags, tag_keys);
  for (const auto& t : tracks) {
    VictimSensorSweep sweep = SweepOf(graph, t, default_view, out.notes);
    if (!sweep.world_T_robot.empty()) out.sweeps.push_back(std::move(sweep));
  }
  return out;
}

Result<io::ReportSummary> WriteGraphReport(const std::string& dir, const grid::OccupancyGrid& grid,
                                           const OutputGraph& output,
                                           const std::vector<AnchoredTrajectory>& tracks,
                                           const mapping::MissionInfo& info,
                                           const BundleOptions& options,
                                           std::vector<std::string>* notes) {
  const GraphReport report = MakeGraphReport(*output.graph, output.tracks, tracks, info,
                                             options.default_victim_sensor, options.victim_parts);
  if (notes != nullptr) *notes = report.notes;
  return WriteReportBundle(dir, grid, report.input, report.sweeps, options);
}

}  // namespace manifold::station
