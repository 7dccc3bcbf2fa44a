#include "seams/SeamEdit.h"

namespace plush {

const char* seamEditActionName(SeamEdit::Action action) {
  switch (action) {
    case SeamEdit::Action::Remove: return "remove";
    case SeamEdit::Action::Restore: return "restore";
    case SeamEdit::Action::Lock: return "lock";
  }
  return "remove";
}

bool seamEditActionFromName(const std::string& name, SeamEdit::Action& action) {
  for (SeamEdit::Action a : {SeamEdit::Action::Remove, SeamEdit::Action::Restore, SeamEdit::Action::Lock})
    if (name == seamEditActionName(a)) {
      action = a;
      return true;
    }
  return false;
}

}  // namespace plush
