// SeamEditCommand: one seam edit by hand on the workbench's undo stack.
// Redo appends the edit to the list the pipeline runs with, undo takes it
// off again; either way the workbench runs again (the seam removal and what
// follows), so undo gives back exactly the pattern before the edit.
#pragma once

#include "seams/SeamEdit.h"

#include <QUndoCommand>

#include <functional>
#include <vector>

namespace plush {

class SeamEditCommand : public QUndoCommand {
 public:
  SeamEditCommand(std::vector<SeamEdit>& edits, const SeamEdit& edit, std::function<void()> changed);
  void redo() override;
  void undo() override;

 private:
  std::vector<SeamEdit>& edits_;
  SeamEdit edit_;
  std::function<void()> changed_;
};

}  // namespace plush
