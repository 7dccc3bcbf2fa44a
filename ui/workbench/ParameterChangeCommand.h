// ParameterChangeCommand: a change of the panel's parameters on the
// workbench's undo stack, beside the seam and model edits, so Ctrl+Z gives
// back the value before and the pattern made with it. Redo and undo hand the
// parameters to the workbench, which shows them and runs.
#pragma once

#include "Parameters.h"

#include <QUndoCommand>

#include <functional>

namespace plush {

class ParameterChangeCommand : public QUndoCommand {
 public:
  /// `apply(p)` shows `p` in the panel and runs.
  ParameterChangeCommand(const Parameters& before, const Parameters& after, std::function<void(const Parameters&)> apply);
  void redo() override;
  void undo() override;

  /// What changed, for the Edit menu: "alpha 0.5 → 0.9", "alpha, beta and h".
  static QString describe(const Parameters& before, const Parameters& after);
  /// Whether `a` and `b` run the same (seam edits aside: they have their own commands).
  static bool same(const Parameters& a, const Parameters& b);

 private:
  Parameters before_, after_;
  std::function<void(const Parameters&)> apply_;
};

}  // namespace plush
