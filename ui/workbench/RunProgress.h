// RunProgress: how far a run of the pipeline is, from the stages that have
// started and ended. A run executes only the stages whose inputs or
// parameters changed, so the work ahead is not known in advance; but once a
// stage starts, every stage downstream of it runs too. The stages ahead are
// therefore the union of the downstream sets of those started so far, and
// the fraction done is the stages ended over them (plus the running stage's
// own fraction when it reports one). It never goes back within a run.
#pragma once

#include <vector>

namespace plush {

class RunProgress {
 public:
  /// `inputs[k]`: the stages stage k reads from directly (indices into the same list).
  explicit RunProgress(std::vector<std::vector<int>> inputs);

  /// A new run: nothing started yet.
  void reset();
  void stageStarted(int stage);
  /// The running stage's own progress in [0, 1], when it can tell.
  void stageProgress(int stage, double fraction);
  void stageEnded(int stage);

  /// Done over the stages known to run, in [0, 1]; -1 before any stage started.
  double fraction() const;
  int stagesEnded() const { return ended_; }
  /// The stages known to run so far (this grows when an unrelated stage starts).
  int stagesAhead() const { return ahead_; }

 private:
  void recount();

  std::vector<std::vector<int>> downstream_;  // per stage: itself and every stage that reads from it, directly or not
  std::vector<bool> willRun_, endedStage_;
  int ended_ = 0, ahead_ = 0;
  int running_ = -1;
  double runningFraction_ = 0.0;
  mutable double shown_ = -1.0;  // the highest fraction given out this run
};

}  // namespace plush
