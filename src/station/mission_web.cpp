#include "station/mission_web.h"

namespace manifold::station {

using usarsim::client::ConnectionState;

MissionWeb::MissionWeb(OperatorView* view, std::string title,
                       std::vector<std::unique_ptr<LiveRobot>>& robots,
                       std::vector<RobotLife>& life, std::vector<TagDropState>& drops,
                       const std::vector<LiveRobotStatus>& statuses)
    : view_(view),
      title_(std::move(title)),
      robots_(robots),
      life_(life),
      drops_(drops),
      statuses_(statuses),
      builder_(ViewBuilderOptions{view != nullptr ? view->options().map_period_s : 1.0}) {}

OperatorRequests MissionWeb::ApplyActions(ExplorationControl* control, SessionRecorder& recorder,
                                          const std::function<void(const std::string&)>& status) {
  OperatorRequests requests;
  if (view_ == nullptr || control == nullptr) return requests;
  OperatorTargets targets{robots_, life_, drops_, statuses_, *control};
  for (const web::Action& action : view_->TakeActions()) {
    recorder.RecordComment(FormatActionRecord(recorder.Now(), action));
    const Status st = ApplyOperatorAction(action, targets, &requests);
    status("operator: " + web::FormatAction(action) +
           (st ? "" : " (" + st.error().Message() + ")"));
  }
  return requests;
}

void MissionWeb::Track() {
  if (view_ == nullptr) return;
  for (std::size_t i = 0; i < statuses_.size(); ++i) {
    builder_.Track(i, statuses_[i].world_T_robot, statuses_[i].sessions);
  }
}

std::vector<RobotFrame> MissionWeb::Frames(const MissionMoment& moment,
                                           const ExplorationControl* control) const {
  const std::vector<exploration::RobotCommand> none;
  const auto& commands = control != nullptr ? control->last_commands() : none;
  std::vector<RobotFrame> frames;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const LiveRobotStatus& s = statuses_[i];
    RobotFrame f;
    f.view.name = robots_[i]->spawn().name;
    f.view.world_T_robot = s.world_T_robot;
    f.view.slam_lag_s = s.last_lag_s;
    f.view.queue_depth = s.queue_depth;
    f.view.last_scan_age_s =
        s.last_scan_receive_s < 0 ? -1.0 : std::max(0.0, moment.session_s - s.last_scan_receive_s);
    f.view.nodes = s.mapping.slam.nodes;
    f.view.distance_m = s.mapping.distance_m;
    f.view.scans_dropped = s.scans_dropped;
    f.view.scan = s.last_scan;
    f.id = robots_[i]->id();
    f.session = s.sessions;
    f.gone = life_[i].gone;
    f.lost = life_[i].spawned && !moment.ended &&
             (life_[i].reconnect_pending || s.connection != ConnectionState::kConnected);
    f.planner_state = life_[i].state;
    if (i < commands.size() && !f.lost && !f.gone) {
      f.planner_state = commands[i].state;
      f.note = commands[i].note;
      f.view.goal_world = commands[i].goal_world;
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

bool MissionWeb::Due(double wall_s) const {
  return view_ != nullptr && wall_s - last_publish_s_ >= view_->options().view_period_s;
}

void MissionWeb::Publish(const MissionMoment& moment, const ExplorationControl* control,
                         const graph::GraphData& graph, const std::vector<graph::Link>& closures) {
  if (view_ == nullptr) return;
  last_publish_s_ = moment.wall_s;
  ViewFrame frame;
  frame.title = title_;
  frame.clock_s = moment.clock_s;
  frame.time_left_s = moment.time_left_s;
  frame.ended = moment.ended;
  frame.robots = Frames(moment, control);
  frame.graph = &graph;
  if (control != nullptr) {
    frame.map = &control->live_map();
    frame.frontiers = &control->planner().frontiers();
  }
  frame.closures = closures;
  web::View view = builder_.Build(frame, moment.wall_s);
  if (moment.ended) {
    view_->PublishFinal(std::move(view));
  } else {
    view_->Publish(std::move(view));
  }
}

}  // namespace manifold::station
