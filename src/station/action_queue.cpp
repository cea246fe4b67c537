#include "station/action_queue.h"

#include <algorithm>
#include <string>

#include "common/text.h"

namespace manifold::station {

ActionQueue::ActionQueue(ActionQueueOptions options) : options_(options) {}

Status ActionQueue::Push(web::Action action, double now_s) {
  std::lock_guard lock(mu_);
  if (!started_) {
    started_ = true;
    tokens_ = options_.burst;
    last_s_ = now_s;
  }
  tokens_ = std::min(options_.burst, tokens_ + std::max(0.0, now_s - last_s_) * options_.max_per_s);
  last_s_ = std::max(last_s_, now_s);
  if (tokens_ < 1.0) {
    ++refused_;
    return Error{"too many actions (at most " + FixedDecimals(options_.max_per_s, 0) +
                     " a second); wait a moment",
                 "station"};
  }
  if (queue_.size() >= options_.capacity) {
    ++refused_;
    return Error{"the station is busy: " + std::to_string(queue_.size()) + " actions waiting",
                 "station"};
  }
  tokens_ -= 1.0;
  ++accepted_;
  queue_.push_back(std::move(action));
  return OkStatus();
}

std::vector<web::Action> ActionQueue::Drain() {
  std::lock_guard lock(mu_);
  std::vector<web::Action> out(std::make_move_iterator(queue_.begin()),
                               std::make_move_iterator(queue_.end()));
  queue_.clear();
  return out;
}

std::size_t ActionQueue::accepted() const {
  std::lock_guard lock(mu_);
  return accepted_;
}

std::size_t ActionQueue::refused() const {
  std::lock_guard lock(mu_);
  return refused_;
}

}  // namespace manifold::station
