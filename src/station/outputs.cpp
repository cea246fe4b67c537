#include "station/outputs.h"

#include <opencv2/core.hpp>

#include "io/atomic_file.h"
#include "io/g2o.h"
#include "io/image_file.h"
#include "io/map_server.h"
#include "mapping/map_image.h"
#include "mapping/render.h"

namespace manifold::station {

grid::OccupancyGrid RenderMap(const graph::GraphData& data, const MapOptions& options) {
  std::vector<mapping::PosedScan> scans;
  scans.reserve(data.num_nodes());
  data.ForEachNode([&](const graph::Node& n) {
    if (n.scan) scans.push_back({n.world_T_node, n.scan.get()});
  });
  return mapping::RenderGrid(scans, options.grid, options.margin_m);
}

Status WriteMapAndGraph(const std::string& dir, const graph::GraphData& data,
                        const std::vector<RobotTrack>& tracks, const MapOptions& options) {
  const grid::OccupancyGrid grid = RenderMap(data, options);
  if (Status s = io::WriteMapServer(grid, dir + "/map"); !s) return s;
  mapping::Annotations annotations;
  annotations.title = options.title;
  for (const auto& t : tracks) {
    mapping::Trajectory traj{t.name, {}};
    traj.points_world.reserve(t.poses.size());
    for (const auto& p : t.poses) traj.points_world.push_back(p.pose.translation());
    annotations.trajectories.push_back(std::move(traj));
  }
  const cv::Mat image = mapping::RenderAnnotated(grid, annotations);
  if (Status s = io::WritePng(image, dir + "/map.png"); !s) return s;
  return io::WriteGraphG2o(dir + "/graph.g2o", data);
}

Status WriteTrajectory(const std::string& path, const RobotTrack& track) {
  return io::WriteTum(path, track.poses);
}

std::string FormatSummaryYaml(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string out;
  for (const auto& [k, v] : fields) out += k + ": " + v + "\n";
  return out;
}

}  // namespace manifold::station
