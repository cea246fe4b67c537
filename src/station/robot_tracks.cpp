#include "station/robot_tracks.h"

namespace manifold::station {

RobotTracks::RobotTracks(RobotId robot, std::string name, graph::Graph* graph,
                         const slam::SlamOptions& options)
    : robot_(robot), name_(std::move(name)), graph_(graph), options_(options) {}

slam::ScanEvent RobotTracks::OnScan(const ScanInput& e) {
  if (!slam_ || e.new_track) {
    if (slam_) finished_.push_back(std::move(slam_));
    slam_ = std::make_unique<slam::RobotSlam>(robot_, graph_, options_,
                                              e.world_T_start.value_or(geometry::SE2()));
    ++stats_.tracks;
    last_pose_.reset();
  }
  const slam::ScanEvent event = slam_->AddScan(e.scan, e.odom_T_robot);
  last_scan_ = e.scan;
  const geometry::SE2 pose = slam_->world_T_robot();
  if (last_pose_) stats_.distance_m += (pose.translation() - last_pose_->translation()).Norm();
  last_pose_ = pose;
  return event;
}

void RobotTracks::OnSighting(const SightingInput& s) {
  ++stats_.sightings;
  if (!slam_ || !slam_->current_node()) {
    ++stats_.sightings_dropped;
    return;
  }
  graph::LandmarkObservation o;
  o.landmark = s.landmark;
  o.node = *slam_->current_node();
  o.node_p_landmark = slam_->node_T_robot() * s.robot_p_landmark;
  o.timestamp_s = s.timestamp_s;
  o.info = s.info;
  if (!graph_->AddObservation(o)) ++stats_.sightings_dropped;
}

const slam::TrajectoryEntry* RobotTracks::last_entry() const {
  return slam_ && !slam_->trajectory().empty() ? &slam_->trajectory().back() : nullptr;
}

geometry::SE2 RobotTracks::world_T_robot() const {
  return slam_ ? slam_->world_T_robot() : geometry::SE2();
}

MappingStats RobotTracks::stats() const {
  MappingStats s = stats_;
  s.slam = {};
  for (const auto& f : finished_) s.slam += f->stats();
  if (slam_) s.slam += slam_->stats();
  return s;
}

std::vector<slam::TrajectoryEntry> RobotTracks::TrajectoryEntries() const {
  std::vector<slam::TrajectoryEntry> out;
  for (const auto& f : finished_) out.insert(out.end(), f->trajectory().begin(), f->trajectory().end());
  if (slam_) out.insert(out.end(), slam_->trajectory().begin(), slam_->trajectory().end());
  return out;
}

}  // namespace manifold::station
