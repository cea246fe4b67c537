#include "station/record_budget.h"

namespace manifold::station {

bool RecordBudget::Allow(double now_s, std::size_t bytes) {
  if (now_s - window_start_s_ >= options_.window_s || now_s < window_start_s_) {
    window_start_s_ = now_s;
    in_window_ = 0;
  }
  if (in_window_ < options_.lines) {
    ++in_window_;
    return true;
  }
  ++skipped_.lines;
  skipped_.bytes += bytes;
  return false;
}

std::optional<RecordBudget::Skipped> RecordBudget::TakeSkipped(double now_s, bool final) {
  if (skipped_.lines == 0) return std::nullopt;
  if (!final && now_s - window_start_s_ < options_.window_s && now_s >= window_start_s_) {
    return std::nullopt;
  }
  const Skipped out = skipped_;
  skipped_ = {};
  return out;
}

}  // namespace manifold::station
