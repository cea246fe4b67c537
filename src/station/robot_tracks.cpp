#include "station/robot_tracks.h"

#include "station/landmark_runs.h"
#include "station/team_mask.h"

namespace manifold::station {

namespace {

template <typename T>
void Merge(std::optional<T>& into, const std::optional<T>& from) {
  if (from) into = from;
}

}  // namespace

RobotTracks::RobotTracks(RobotId robot, std::string name, graph::Graph* graph,
                         const slam::SlamOptions& options, TeamBoard* team)
    : robot_(robot), name_(std::move(name)), graph_(graph), options_(options), team_(team) {}

slam::ScanEvent RobotTracks::OnScan(const ScanInput& e) {
  if (!slam_ || e.new_track) {
    // A new track on a clock that went back: the server was restarted (landmark_runs.h).
    const bool restarted =
        last_scan_ && e.scan->timestamp_s < last_scan_->timestamp_s - kRunClockBackS;
    if (slam_) {
      FinishTrack();
      finished_.push_back(std::move(slam_));
    }
    run_ += restarted ? 1 : 0;
    slam_ = std::make_unique<slam::RobotSlam>(robot_, graph_, options_,
                                              e.world_T_start.value_or(geometry::SE2()));
    ++stats_.tracks;
    last_pose_.reset();
    last_odom_.reset();
    recent_.Clear();
    if (team_) team_->Withdraw(robot_);
  }
  std::shared_ptr<const scan::LaserScan> scan = e.scan;
  if (team_) {
    // Where the scan was taken: the last estimate moved by the odometry since (the mask's
    // margin covers the rest), the start pose for a track's first scan.
    geometry::SE2 guess = slam_->world_T_robot();
    if (!last_pose_) {
      guess = e.world_T_start.value_or(geometry::SE2());
    } else if (last_odom_ && e.odom_T_robot) {
      guess = guess * (last_odom_->Inverse() * *e.odom_T_robot);
    }
    // Only the teammates in the laser's reach can be masked: the others are left out of the
    // recording too.
    const std::vector<geometry::Point2> others =
        recorded_masks_ != nullptr
            ? recorded_masks_->Take(name_, scan->timestamp_s)
            : TeammatesInReach(*scan, guess, team_->Others(robot_, scan->timestamp_s, kTeamMaxDtS));
    if (mask_sink_ && !others.empty()) mask_sink_(scan->timestamp_s, others);
    scan = MaskTeammates(scan, guess, others);
  }
  const slam::ScanEvent event = slam_->AddScan(scan, e.odom_T_robot);
  last_scan_ = e.scan;
  last_odom_ = e.odom_T_robot;
  const geometry::SE2 pose = slam_->world_T_robot();
  if (team_) team_->Publish(robot_, e.scan->timestamp_s, pose.translation());
  if (last_pose_) stats_.distance_m += (pose.translation() - last_pose_->translation()).Norm();
  last_pose_ = pose;
  if (!slam_->trajectory().empty()) recent_.Add(slam_->trajectory().back(), pose);
  // The readings this scan's time has caught up with, in their order.
  std::vector<Reading> still_waiting;
  for (const Reading& r : waiting_) {
    if (TimeOf(r) <= recent_.last_time_s()) {
      Anchor(r, *recent_.At(TimeOf(r)));
    } else {
      still_waiting.push_back(r);
    }
  }
  waiting_ = std::move(still_waiting);
  return event;
}

double RobotTracks::TimeOf(const Reading& r) {
  return std::visit([](const auto& x) { return x.timestamp_s; }, r);
}

void RobotTracks::Place(const Reading& r) {
  if (recent_.empty()) return Drop(r);  // before the track's first scan: nowhere to put it
  const double t = TimeOf(r);
  if (t > recent_.last_time_s() || !waiting_.empty()) {
    waiting_.push_back(r);  // behind those already waiting, to keep their order
    return;
  }
  if (t < recent_.first_time_s() - kMaxWaitS) return Drop(r);
  Anchor(r, *recent_.At(t));
}

void RobotTracks::Anchor(const Reading& r, const slam::TrajectoryEntry& at) {
  if (const auto* s = std::get_if<SightingInput>(&r)) {
    graph::LandmarkObservation o;
    o.landmark = InRun(s->landmark, run_);
    o.node = at.node;
    o.node_p_landmark = at.node_T_robot * s->robot_p_landmark;
    o.timestamp_s = s->timestamp_s;
    o.info = s->info;
    if (!graph_->AddObservation(o)) ++stats_.sightings_dropped;
  } else if (const auto* v = std::get_if<VictimSensorInput>(&r)) {
    report_.victim_sensor.push_back(at);
    for (const VictimPartInput& p : v->parts) {
      report_.victim_parts.push_back({at, p.part_name, p.robot_p_part});
    }
  } else {
    report_.tag_releases.push_back(at);
  }
}

void RobotTracks::Drop(const Reading& r) {
  if (std::holds_alternative<SightingInput>(r)) ++stats_.sightings_dropped;
}

void RobotTracks::OnSighting(const SightingInput& s) {
  ++stats_.sightings;
  Place(s);
}

void RobotTracks::OnVictimSensor(const VictimSensorInput& report) {
  VictimSensorSettings& known = report_.victim_sensor_settings;
  Merge(known.range_m, report.settings.range_m);
  Merge(known.fov_rad, report.settings.fov_rad);
  Merge(known.robot_T_sensor, report.settings.robot_T_sensor);
  Place(report);
}

void RobotTracks::OnTagRelease(const TagReleaseInput& release) { Place(release); }

std::optional<slam::ScanEvent> RobotTracks::OnInput(const StreamInput& input) {
  if (const auto* scan = std::get_if<ScanInput>(&input)) return OnScan(*scan);
  if (const auto* s = std::get_if<SightingInput>(&input)) OnSighting(*s);
  if (const auto* v = std::get_if<VictimSensorInput>(&input)) OnVictimSensor(*v);
  if (const auto* t = std::get_if<TagReleaseInput>(&input)) OnTagRelease(*t);
  return std::nullopt;
}

void RobotTracks::FinishTrack() {
  for (const Reading& r : waiting_) {
    if (!recent_.empty() && TimeOf(r) <= recent_.last_time_s() + kMaxWaitS) {
      Anchor(r, *recent_.At(TimeOf(r)));
    } else {
      Drop(r);
    }
  }
  waiting_.clear();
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
  for (const auto& f : finished_)
    out.insert(out.end(), f->trajectory().begin(), f->trajectory().end());
  if (slam_) out.insert(out.end(), slam_->trajectory().begin(), slam_->trajectory().end());
  return out;
}

}  // namespace manifold::station
