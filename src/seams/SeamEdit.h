// A seam edit by hand (the workbench's remove, restore and lock): an action
// and a point near the seam it means. A point rather than a segment number,
// so an edit still means the same seam after the segments are numbered anew
// (another alpha, a project loaded on another day).
#pragma once

#include <array>
#include <string>

namespace plush {

struct SeamEdit {
  enum class Action { Remove, Restore, Lock };
  Action action = Action::Remove;
  // On the prepared mesh (centred, unit bounding-box diagonal), the frame of
  // fields.vtp and of the workbench's views.
  std::array<double, 3> point{0.0, 0.0, 0.0};

  bool operator==(const SeamEdit& o) const { return action == o.action && point == o.point; }
  bool operator!=(const SeamEdit& o) const { return !(*this == o); }
};

/// "remove", "restore", "lock".
const char* seamEditActionName(SeamEdit::Action action);
/// The action of a name; false when `name` is none of them.
bool seamEditActionFromName(const std::string& name, SeamEdit::Action& action);

/// What became of one edit in a run.
struct SeamEditOutcome {
  SeamEdit edit;
  bool applied = false;
  std::string message;  // what was done, or why it was refused
};

}  // namespace plush
