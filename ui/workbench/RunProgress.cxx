#include "RunProgress.h"

#include <algorithm>
#include <functional>

namespace plush {

RunProgress::RunProgress(std::vector<std::vector<int>> inputs) {
  const int n = static_cast<int>(inputs.size());
  downstream_.assign(n, {});
  // Stage k is downstream of s when s is k or an input of k, or upstream of one.
  std::vector<std::vector<bool>> upstream(n, std::vector<bool>(n, false));
  std::function<void(int, int)> mark = [&](int k, int s) {
    if (upstream[k][s]) return;
    upstream[k][s] = true;
    for (int in : inputs[s])
      if (in >= 0 && in < n) mark(k, in);
  };
  for (int k = 0; k < n; ++k) mark(k, k);
  for (int s = 0; s < n; ++s)
    for (int k = 0; k < n; ++k)
      if (upstream[k][s]) downstream_[s].push_back(k);
  reset();
}

void RunProgress::reset() {
  willRun_.assign(downstream_.size(), false);
  endedStage_.assign(downstream_.size(), false);
  ended_ = ahead_ = 0;
  running_ = -1;
  runningFraction_ = 0.0;
  shown_ = -1.0;
}

void RunProgress::stageStarted(int stage) {
  if (stage < 0 || stage >= static_cast<int>(downstream_.size())) return;
  for (int k : downstream_[stage]) willRun_[k] = true;
  running_ = stage;
  runningFraction_ = 0.0;
  recount();
}

void RunProgress::stageProgress(int stage, double fraction) {
  if (stage == running_) runningFraction_ = std::clamp(fraction, 0.0, 1.0);
}

void RunProgress::stageEnded(int stage) {
  if (stage < 0 || stage >= static_cast<int>(downstream_.size())) return;
  endedStage_[stage] = true;
  willRun_[stage] = true;
  if (stage == running_) running_ = -1, runningFraction_ = 0.0;
  recount();
}

void RunProgress::recount() {
  ahead_ = static_cast<int>(std::count(willRun_.begin(), willRun_.end(), true));
  ended_ = static_cast<int>(std::count(endedStage_.begin(), endedStage_.end(), true));
}

double RunProgress::fraction() const {
  if (ahead_ == 0) return -1.0;
  const double now = std::min(1.0, (ended_ + (running_ >= 0 ? runningFraction_ : 0.0)) / ahead_);
  shown_ = std::max(shown_, now);
  return shown_;
}

}  // namespace plush
