#include "SeamEditCommand.h"

#include <utility>

namespace plush {

SeamEditCommand::SeamEditCommand(std::vector<SeamEdit>& edits, const SeamEdit& edit, std::function<void()> changed)
    : edits_(edits), edit_(edit), changed_(std::move(changed)) {
  const char* verb = edit.action == SeamEdit::Action::Remove    ? "Remove seam"
                     : edit.action == SeamEdit::Action::Restore ? "Restore candidate seam"
                                                                : "Lock seam";
  setText(verb);
}

void SeamEditCommand::redo() {
  edits_.push_back(edit_);
  changed_();
}

void SeamEditCommand::undo() {
  // The stack undoes in order, so this edit is the last one.
  if (!edits_.empty()) edits_.pop_back();
  changed_();
}

}  // namespace plush
