#include "station/replay_view.h"

#include <algorithm>

namespace manifold::station {

namespace {

// The exploration's map settings of a mission (MissionOptions::live_map): the same picture.
grid::GridOptions ReplayMapOptions() {
  grid::GridOptions o;
  o.resolution_m = 0.05;
  o.max_range_m = 8.0;
  return o;
}

}  // namespace

void ReplayPacer::WaitUntil(double t_s) {
  if (options_.speed <= 0.0) return;
  const double now = clock_.NowS();
  if (!started_) {
    started_ = true;
    wall0_s_ = now;
    data0_s_ = t_s;
    return;
  }
  const double wait = wall0_s_ + (t_s - data0_s_) / options_.speed - now;
  if (wait > options_.max_wait_s) {  // a gap in the recording: carry on from here
    wall0_s_ = now;
    data0_s_ = t_s;
    return;
  }
  if (wait > 0.0) clock_.SleepS(wait);
}

ReplayView::ReplayView(OperatorView* view, std::string title, double speed, MissionClock& clock)
    : view_(view),
      title_(std::move(title)),
      speed_(speed),
      clock_(clock),
      pacer_({speed, 5.0}, clock),
      map_(ReplayMapOptions()),
      builder_(ViewBuilderOptions{view != nullptr ? view->options().map_period_s : 1.0}) {}

void ReplayView::OnInput(const StreamInput& input, double progress, const graph::Graph& graph,
                         const Robots& robots) {
  const auto* scan = std::get_if<ScanInput>(&input);
  if (scan == nullptr) return;
  const double t = scan->scan->timestamp_s;
  if (first_s_ < 0) first_s_ = t;
  now_s_ = std::max(now_s_, t);
  last_scan_s_[scan->robot] = t;
  progress_ = progress;
  pacer_.WaitUntil(t);
  if (view_ == nullptr) return;
  if (const auto it = robots.find(scan->robot); it != robots.end()) {
    builder_.Track(IndexOf(scan->robot), it->second->world_T_robot(),
                   static_cast<int>(it->second->stats().tracks));
  }
  const double wall = clock_.NowS();
  if (wall - last_publish_s_ < view_->options().view_period_s) return;
  last_publish_s_ = wall;
  Publish(graph, robots, false);
}

std::size_t ReplayView::IndexOf(const std::string& name) {
  const auto it = std::find(order_.begin(), order_.end(), name);
  if (it != order_.end()) return static_cast<std::size_t>(it - order_.begin());
  order_.push_back(name);
  return order_.size() - 1;
}

void ReplayView::Finish(const graph::Graph& graph, const Robots& robots) {
  progress_ = 1.0;
  if (view_ != nullptr) Publish(graph, robots, true);
}

void ReplayView::Publish(const graph::Graph& graph, const Robots& robots, bool ended) {
  const auto snapshot = graph.Snapshot();
  map_.Update(*snapshot);
  ViewFrame frame;
  frame.title = title_;
  frame.mode = "replay";
  frame.replay_speed = speed_;
  frame.ended = ended;
  frame.clock_s = first_s_ < 0 ? 0.0 : now_s_ - first_s_;
  // Data left, estimated from the share of the log read.
  frame.time_left_s = progress_ > 0.01 ? frame.clock_s * (1.0 - progress_) / progress_ : -1.0;
  for (const auto& [name, tracks] : robots) IndexOf(name);
  for (const std::string& name : order_) {
    const auto found = robots.find(name);
    if (found == robots.end()) continue;  // cannot happen: robots are never removed
    const auto& tracks = found->second;
    RobotFrame f;
    f.view.name = name;
    f.id = tracks->robot();
    if (tracks->started()) f.view.world_T_robot = tracks->world_T_robot();
    const MappingStats stats = tracks->stats();
    f.view.nodes = stats.slam.nodes;
    f.view.distance_m = stats.distance_m;
    f.view.scan = tracks->last_scan();
    const auto last = last_scan_s_.find(name);
    f.view.last_scan_age_s = last == last_scan_s_.end() ? -1.0 : now_s_ - last->second;
    f.session = static_cast<int>(stats.tracks);
    f.planner_state = tracks->started() ? (ended ? "done" : "replay") : "";
    frame.robots.push_back(std::move(f));
  }
  frame.graph = snapshot.get();
  frame.map = &map_;
  web::View view = builder_.Build(frame, clock_.NowS());
  if (ended) {
    view_->PublishFinal(std::move(view));
  } else {
    view_->Publish(std::move(view));
  }
}

}  // namespace manifold::station
