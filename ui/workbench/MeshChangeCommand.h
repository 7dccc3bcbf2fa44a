// MeshChangeCommand: a change of the model itself on the workbench's undo
// stack (a part moved and merged back). Redo and undo switch the file the
// workbench runs on; the seam edits of the model before are set aside and
// come back with it, since they are points on that model.
#pragma once

#include "seams/SeamEdit.h"

#include <QString>
#include <QUndoCommand>

#include <functional>
#include <vector>

namespace plush {

class MeshChangeCommand : public QUndoCommand {
 public:
  /// `show(path, edits)` makes `path` the model, with these seam edits, and runs.
  MeshChangeCommand(const QString& text, QString before, QString after, std::vector<SeamEdit> editsBefore,
                    std::function<void(const QString&, const std::vector<SeamEdit>&)> show);
  void redo() override;
  void undo() override;

 private:
  QString before_, after_;
  std::vector<SeamEdit> editsBefore_;
  std::function<void(const QString&, const std::vector<SeamEdit>&)> show_;
};

}  // namespace plush
