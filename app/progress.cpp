#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace manifold::app {

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), enabled_(::isatty(2) != 0) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(double fraction) {
  if (!enabled_) return;
  const int permille = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0);
  if (permille / 10 == last_permille_ / 10) return;
  last_permille_ = permille;
  constexpr int kWidth = 40;
  const int filled = permille * kWidth / 1000;
  std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%%", label_.c_str(), filled,
               "########################################", kWidth - filled, "", permille / 10.0);
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (enabled_ && last_permille_ >= 0) std::fprintf(stderr, "\n");
  enabled_ = false;
}

}  // namespace manifold::app
