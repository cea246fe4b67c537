// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <string>

namespace manifold::app {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void Update(double fraction);  // 0..1; redraws at most every 1% or so
  void Finish();

 private:
  std::string label_;
  bool enabled_ = false;
  int last_permille_ = -1;
};

}  // namespace manifold::app
