// PartEditDialog: editing the model by parts (non-modal). The part is the
// one picked with the "Select part" tool (or typed); move, turn and scale
// it, then "Merge back and run" hands the placement to the workbench, which
// merges the part back into the model and runs the pattern on the result.
#pragma once

#include "parts/EditPart.h"

#include <QDialog>

#include <array>

class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace plush {

class PartEditDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PartEditDialog(QWidget* parent = nullptr);

  /// The model's parts: how many, where they come from, a line on the selected one.
  void setParts(int parts, const QString& source, int selected, const QString& about);
  int part() const;
  PartPlacement placement() const;
  void setPlacement(const PartPlacement& placement);

 signals:
  void partChosen(int part);
  void mergeRequested(int part, const plush::PartPlacement& placement);

 private:
  QSpinBox* part_ = nullptr;
  QLabel* about_ = nullptr;
  std::array<QDoubleSpinBox*, 3> move_{}, turn_{};
  QDoubleSpinBox* scale_ = nullptr;
};

}  // namespace plush
