#include "station/online_closer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "slam/loop_closure.h"
#include "slam/online_refit.h"
#include "station/outputs.h"

namespace manifold::station {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

OnlineCloser::OnlineCloser(graph::Graph* graph,
                           const std::vector<std::unique_ptr<LiveRobot>>* robots,
                           const config::SlamConfig& config)
    : graph_(graph), robots_(robots), config_(config), period_(config::OnlinePeriodNodes(config)) {}

OnlineCloser::~OnlineCloser() { Join(); }

bool OnlineCloser::MaybeStart() {
  if (period_ <= 0 || busy_.load()) return false;
  auto before = graph_->Snapshot();
  if (before->num_nodes() < nodes_at_last_start_ + static_cast<std::size_t>(period_)) return false;
  Join();  // the last pass has ended (not busy): reap its thread
  nodes_at_last_start_ = before->num_nodes();
  busy_ = true;
  thread_ = std::thread([this, before = std::move(before)]() mutable { Pass(std::move(before)); });
  return true;
}

void OnlineCloser::Join() {
  if (thread_.joinable()) thread_.join();
}

OnlineClosingStats OnlineCloser::stats() const {
  std::lock_guard lock(stats_mu_);
  return stats_;
}

void OnlineCloser::Pass(std::shared_ptr<const graph::GraphData> before) {
  const auto t0 = Clock::now();
  auto closed = slam::CloseLoops(*before, OnlineLoopClosureOptionsOf(config_, true), first_b_);
  const double search_s = Since(t0);
  before->ForEachNode([&](const graph::Node& n) {
    std::uint32_t& next = first_b_[n.id.robot];
    next = std::max(next, n.id.index + 1);
  });
  Result<std::size_t> added = closed ? Apply(*before, *closed) : Result<std::size_t>(closed.error());
  {
    std::lock_guard lock(stats_mu_);
    stats_.search_s += search_s;
    if (added) {
      ++stats_.passes;
      stats_.links += *added;
    } else {
      ++stats_.failed;
    }
  }
  if (!added) spdlog::warn("online loop closing: {}", added.error().Message());
  busy_ = false;
}

Result<std::size_t> OnlineCloser::Apply(const graph::GraphData& before,
                                        const slam::LoopClosureResult& closed) {
  std::vector<LiveRobot*> order;
  for (const auto& r : *robots_) order.push_back(r.get());
  std::sort(order.begin(), order.end(),
            [](const LiveRobot* a, const LiveRobot* b) { return a->id() < b->id(); });
  const auto t0 = Clock::now();
  std::vector<std::unique_lock<std::mutex>> parked;
  for (LiveRobot* r : order) parked.push_back(r->ParkSlam());
  auto added = slam::ApplyRefit(*graph_, before, closed);
  if (added) {
    const auto refitted = graph_->Snapshot();
    for (LiveRobot* r : order) r->ResyncSlam(*refitted);
  }
  parked.clear();
  const double parked_s = Since(t0);
  std::lock_guard lock(stats_mu_);
  stats_.parked_s += parked_s;
  stats_.max_parked_s = std::max(stats_.max_parked_s, parked_s);
  return added;
}

}  // namespace manifold::station
