// The web server's traffic (server_impl.h): views out, from Publish() through the encoder
// thread to every viewer on the I/O thread; viewers' messages in, to the station's sink.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "web/auth.h"
#include "web/json_reader.h"
#include "web/server_impl.h"

namespace manifold::web {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr std::size_t kMaxPageErrorBytes = 500;
constexpr std::size_t kLogBudget = 20;

// The "id" of a message that failed to parse as a request, when it has one (0 otherwise), so
// the page can tell which of its requests failed.
std::uint64_t RequestId(const std::string& text) {
  auto json = ParseJson(text);
  if (!json.ok()) return 0;
  const JsonValue* n = json->Find("id");
  if (n == nullptr || n->number() == nullptr || *n->number() < 0 || *n->number() > 9e15) return 0;
  return static_cast<std::uint64_t>(*n->number());
}

}  // namespace

// A viewer's complaints (bad messages, refused actions, page errors) reach the log up to
// kLogBudget times, so a misbehaving page cannot flood it; they are all counted in the stats.
bool Server::Impl::LogBudget(const Viewer& viewer) {
  return ++log_lines_by_viewer_[viewer.id()] <= kLogBudget;
}

void Server::Impl::OnMessage(ViewerId id, const std::string& text) {
  const auto it = viewers_.find(id);
  if (it == viewers_.end()) return;
  Viewer& viewer = *it->second;
  auto message = ParseClientMessage(text);
  if (!message) {
    if (LogBudget(viewer)) {
      spdlog::warn("web: viewer {} sent a bad message: {}", viewer.peer(),
                   message.error().Message());
    }
    Count([](ServerStats& s) { ++s.bad_messages; });
    return viewer.SendReply(EncodeReply(RequestId(text), message.error()));
  }
  if (const auto* action = std::get_if<ActionRequest>(&*message))
    return HandleAction(viewer, *action);
  if (const auto* report = std::get_if<PageErrorReport>(&*message)) {
    return OnPageError(viewer, report->message);
  }
  viewer.selected_robot = std::get<SelectRequest>(*message).robot;
  SendScan(viewer);
}

void Server::Impl::HandleAction(Viewer& viewer, const ActionRequest& request) {
  Status status = OkStatus();
  if (!TokenMatches(request.token, token_)) {
    status = Error{"needs the operator token", ToString(request.action.kind)};
  } else if (!frame_) {
    status = Error{"no view published yet", ToString(request.action.kind)};
  } else {
    std::vector<std::string> robots;
    for (const RobotView& r : frame_->view->robots) robots.push_back(r.name);
    status = ValidateAction(request.action, robots);
    if (status && !sink_) status = Error{"this server takes no actions", "web"};
    if (status) status = sink_(request.action);
  }
  if (status || LogBudget(viewer)) {  // every accepted action, refusals within the budget
    spdlog::info("web: action '{}' from {}: {}", FormatAction(request.action), viewer.peer(),
                 status ? "accepted" : status.error().Message());
  }
  const bool ok = status.ok();
  Count([ok](ServerStats& s) { ok ? ++s.actions_accepted : ++s.actions_refused; });
  viewer.SendReply(EncodeReply(request.id, status));
}

void Server::Impl::OnPageError(Viewer& viewer, std::string message) {
  if (message.size() > kMaxPageErrorBytes) message.resize(kMaxPageErrorBytes);
  if (LogBudget(viewer)) spdlog::warn("web: page error at viewer {}: {}", viewer.peer(), message);
  std::lock_guard<std::mutex> lock(stats_mu_);
  ++stats_.page_errors;
  page_errors_.push_back(std::move(message));
  while (page_errors_.size() > options_.max_page_errors) page_errors_.pop_front();
}

// The selected robot's scan of the current frame, encoded once per frame and robot.
void Server::Impl::SendScan(Viewer& viewer) {
  if (!frame_ || viewer.selected_robot.empty()) return;
  auto it = scans_.find(viewer.selected_robot);
  if (it == scans_.end()) {
    for (const RobotView& r : frame_->view->robots) {
      if (r.name != viewer.selected_robot) continue;
      std::string scan = EncodeScan(r, frame_->sequence, options_.encode);
      if (scan.empty()) return;
      it = scans_.emplace(r.name, std::make_shared<const std::string>(std::move(scan))).first;
    }
    if (it == scans_.end()) return;
  }
  viewer.SendScan(it->second);
}

// Moves only: a view the encoder never took goes to discarded_, which the encoder frees, so the
// caller pays neither for encoding nor for freeing.
void Server::Impl::Publish(View view) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (pending_) discarded_.push_back(std::move(*pending_));
    pending_ = std::move(view);
  }
  cv_.notify_one();
  Count([](ServerStats& s) { ++s.views_published; });
}

void Server::Impl::EncoderLoop() {
  while (true) {
    std::optional<View> view;
    std::vector<View> discarded;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      view.swap(pending_);
      discarded.swap(discarded_);
    }
    discarded.clear();
    auto frame = Encode(std::move(*view));
    asio::post(io_, [this, frame = std::move(frame)]() mutable { OnFrame(std::move(frame)); });
  }
}

// The map first (when it changed), then the view; each timed for the stats.
std::shared_ptr<const Frame> Server::Impl::Encode(View view) {
  double map_s = 0.0;
  if (encoder_.MapChanged(view)) {
    const auto t0 = Clock::now();
    encoder_.EncodeMap(view);
    map_s = Since(t0);
  }
  const auto t1 = Clock::now();
  auto frame = encoder_.Encode(std::move(view));
  const double view_s = Since(t1);
  Count([&](ServerStats& s) {
    ++s.views_encoded;
    s.encode_s += view_s;
    s.max_encode_s = std::max(s.max_encode_s, view_s);
    if (map_s > 0.0) ++s.maps_encoded, s.map_encode_s += map_s;
  });
  return frame;
}

void Server::Impl::OnFrame(std::shared_ptr<const Frame> frame) {
  frame_ = std::move(frame);
  scans_.clear();
  auto viewers = viewers_;  // a viewer may drop itself while sending
  for (auto& [id, viewer] : viewers) {
    viewer->SendMap(frame_->map_revision, frame_->map_message);
    viewer->SendView(frame_->view_message);
    SendScan(*viewer);
  }
}

}  // namespace manifold::web
