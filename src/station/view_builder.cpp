#include "station/view_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "station/outputs.h"

namespace manifold::station {

namespace {

using web::RobotState;

bool StartsWith(const std::string& s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

RobotState FromPlanner(const std::string& words, std::string* detail) {
  if (words.empty() || words == "starting" || words == "waiting for map") {
    *detail = words;
    return RobotState::kStarting;
  }
  if (StartsWith(words, "going to frontier")) {
    *detail = words.substr(std::string_view("going to ").size());  // "frontier 3"
    return RobotState::kGoingToFrontier;
  }
  if (words == "going to operator goal") return RobotState::kGoingToGoal;
  if (words == "paused") return RobotState::kPaused;
  if (words == "recovering") return RobotState::kRecovering;
  if (words == "done") return RobotState::kDone;
  if (words != "exploring") *detail = words;  // "scanning", "no path", "replay", ...
  return RobotState::kExploring;
}

std::vector<web::LandmarkView> Landmarks(const graph::GraphData& data) {
  std::vector<web::LandmarkView> out;
  for (const LandmarkEstimate& l : EstimateLandmarks(data)) {
    std::string label = std::to_string(l.id.id);
    // A victim's observation carries its name first ("victim1 injured"), as map.png shows it.
    if (l.id.type == LandmarkType::kVictim && !l.info.empty()) {
      label = l.info.substr(0, l.info.find(' '));
    }
    out.push_back({l.id, label, l.world_p});
  }
  return out;
}

// Closure links of `data` and the extra ones, between their nodes' poses in `data`.
std::vector<web::ClosureView> Closures(const graph::GraphData& data,
                                       const std::vector<graph::Link>& extra) {
  std::vector<web::ClosureView> out;
  auto add = [&](const graph::Link& link) {
    if (link.kind != graph::LinkKind::kLoopClosure && link.kind != graph::LinkKind::kLandmarkMerge)
      return;
    const graph::Node* a = data.FindNode(link.from);
    const graph::Node* b = data.FindNode(link.to);
    if (a == nullptr || b == nullptr) return;
    out.push_back(
        {a->world_T_node.translation(), b->world_T_node.translation(), graph::ToString(link.kind)});
  };
  data.links().ForEach(add);
  for (const auto& link : extra) add(link);
  return out;
}

// One entry per component of `data` with the names of the robots whose nodes it holds; the
// index of each robot's current component (its newest node's) in *component_of.
std::vector<web::ComponentView> Components(const graph::GraphData& data,
                                           const std::vector<RobotFrame>& robots,
                                           std::vector<int>* component_of) {
  std::map<graph::ComponentId, std::size_t> index;
  std::vector<web::ComponentView> out;
  for (const graph::Component& c : data.components()) {
    index[c.id] = out.size();
    out.push_back({{}, c.num_nodes});
  }
  std::map<RobotId, std::string> names;
  for (const RobotFrame& r : robots) names[r.id] = r.view.name;
  std::vector<std::set<std::string>> members(out.size());
  data.ForEachNode([&](const graph::Node& n) {
    const auto c = index.find(n.component);
    const auto name = names.find(n.id.robot);
    if (c != index.end() && name != names.end()) members[c->second].insert(name->second);
  });
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].robots.assign(members[i].begin(), members[i].end());
  }
  component_of->clear();
  for (const RobotFrame& r : robots) {
    const graph::Node* last = data.LastNode(r.id);
    const auto c = last != nullptr ? index.find(last->component) : index.end();
    component_of->push_back(c != index.end() ? static_cast<int>(c->second) : -1);
  }
  return out;
}

// The image cut to the cells that are not unknown and `margin` cells around them (the image
// itself when it holds no known cell).
web::MapImage CropToKnown(web::MapImage image, int margin) {
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = &image.cells[static_cast<std::size_t>(y) * image.width];
    for (int x = 0; x < image.width; ++x) {
      if (row[x] == web::kMapUnknown) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x);
      y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return image;
  x0 = std::max(0, x0 - margin), y0 = std::max(0, y0 - margin);
  x1 = std::min(image.width - 1, x1 + margin), y1 = std::min(image.height - 1, y1 + margin);
  web::MapImage out;
  out.revision = image.revision;
  out.resolution_m = image.resolution_m;
  out.origin_world =
      image.origin_world + geometry::Point2{x0 * image.resolution_m, y0 * image.resolution_m};
  out.width = x1 - x0 + 1;
  out.height = y1 - y0 + 1;
  out.cells.reserve(static_cast<std::size_t>(out.width) * out.height);
  for (int y = y0; y <= y1; ++y) {
    const auto row = image.cells.begin() + static_cast<std::ptrdiff_t>(y) * image.width;
    out.cells.insert(out.cells.end(), row + x0, row + x1 + 1);
  }
  return out;
}

}  // namespace

RobotState RobotStateOf(const RobotFrame& robot, std::string* detail) {
  detail->clear();
  RobotState state;
  if (robot.gone) {
    state = RobotState::kDisconnected;
  } else if (robot.lost) {
    state = RobotState::kLost;
    *detail = "reconnecting";
  } else {
    state = FromPlanner(robot.planner_state, detail);
  }
  if (!robot.note.empty()) *detail += (detail->empty() ? "" : "; ") + robot.note;
  return state;
}

ViewBuilder::ViewBuilder(ViewBuilderOptions options) : options_(options) {}

void ViewBuilder::Track(std::size_t index, const std::optional<geometry::SE2>& world_T_robot,
                        int session) {
  if (index >= trails_.size()) trails_.resize(index + 1);
  Trail& trail = trails_[index];
  if (trail.session != session) {
    trail.points.clear();
    trail.session = session;
  }
  if (!world_T_robot) return;
  const geometry::Point2 p = world_T_robot->translation();
  if (!trail.points.empty() && (p - trail.points.back()).Norm() < options_.trail_spacing_m) return;
  trail.points.push_back(p);
  if (trail.points.size() > options_.max_trail_points) {
    // Every other point, the newest kept.
    std::vector<geometry::Point2> thinned;
    for (std::size_t i = trail.points.size() % 2 == 0 ? 1 : 0; i < trail.points.size(); i += 2) {
      thinned.push_back(trail.points[i]);
    }
    trail.points = std::move(thinned);
  }
}

void ViewBuilder::UpdateMap(const LiveMap& map, double now_s) {
  const std::pair<std::size_t, std::size_t> key{map.nodes_inserted(), map.full_renders()};
  if (map_ && (key == map_key_ || now_s - last_map_s_ < options_.map_period_s)) return;
  if (map.grid().empty()) return;
  map_key_ = key;
  last_map_s_ = now_s;
  const int margin = static_cast<int>(std::ceil(options_.map_margin_m / map.grid().resolution_m()));
  map_ = std::make_shared<const web::MapImage>(
      CropToKnown(web::MapImageFromGrid(map.grid(), ++map_revision_), margin));
}

web::View ViewBuilder::Build(const ViewFrame& frame, double now_s) {
  web::View view;
  view.title = frame.title;
  view.mode = frame.mode;
  view.clock_s = frame.clock_s;
  view.time_left_s = frame.time_left_s;
  view.replay_speed = frame.replay_speed;
  view.ended = frame.ended;
  std::vector<int> component_of(frame.robots.size(), -1);
  if (frame.graph != nullptr) {
    view.landmarks = Landmarks(*frame.graph);
    view.closures = Closures(*frame.graph, frame.closures);
    view.components = Components(*frame.graph, frame.robots, &component_of);
  }
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const RobotFrame& r = frame.robots[i];
    Track(i, r.view.world_T_robot, r.session);
    web::RobotView robot = r.view;
    robot.state = RobotStateOf(r, &robot.detail);
    robot.trail_world = trails_[i].points;
    robot.component = component_of[i];
    view.robots.push_back(std::move(robot));
  }
  if (frame.frontiers != nullptr) {
    for (const auto& f : *frame.frontiers) view.frontiers.push_back({f.goal_world, f.size_m});
  }
  if (frame.map != nullptr) UpdateMap(*frame.map, now_s);
  view.map = map_;
  return view;
}

}  // namespace manifold::station
