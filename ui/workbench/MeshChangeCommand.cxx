#include "MeshChangeCommand.h"

#include <utility>

namespace plush {

MeshChangeCommand::MeshChangeCommand(const QString& text, QString before, QString after,
                                     std::vector<SeamEdit> editsBefore,
                                     std::function<void(const QString&, const std::vector<SeamEdit>&)> show)
    : before_(std::move(before)), after_(std::move(after)), editsBefore_(std::move(editsBefore)),
      show_(std::move(show)) {
  setText(text);
}

void MeshChangeCommand::redo() { show_(after_, {}); }

void MeshChangeCommand::undo() { show_(before_, editsBefore_); }

}  // namespace plush
