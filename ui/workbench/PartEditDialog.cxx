#include "PartEditDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>

namespace plush {

PartEditDialog::PartEditDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle("Edit a part");
  auto* form = new QFormLayout(this);
  part_ = new QSpinBox(this);
  part_->setToolTip("the part to edit; or click on it with the Select part tool");
  about_ = new QLabel("pick a part with the Select part tool", this);
  form->addRow("Part", part_);
  form->addRow(about_);
  auto row = [&](const char* label, std::array<QDoubleSpinBox*, 3>& boxes, double range, double step,
                 const char* suffix) {
    auto* line = new QHBoxLayout;
    for (auto*& box : boxes) {
      box = new QDoubleSpinBox(this);
      box->setRange(-range, range);
      box->setSingleStep(step);
      box->setDecimals(3);
      box->setSuffix(suffix);
      line->addWidget(box);
    }
    form->addRow(label, line);
  };
  // The model as the views show it has a unit diagonal: moves are fractions of it.
  row("Move x, y, z (model diagonals)", move_, 1.0, 0.01, "");
  row("Turn about x, y, z", turn_, 180.0, 5.0, "°");
  scale_ = new QDoubleSpinBox(this);
  scale_->setRange(0.2, 5.0);
  scale_->setSingleStep(0.05);
  scale_->setValue(1.0);
  form->addRow("Scale", scale_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* merge = buttons->addButton("Merge back and run", QDialogButtonBox::ApplyRole);
  merge->setToolTip("close the part and the rest, place the part, union them and pattern the result (undo: Edit > Undo)");
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::hide);
  connect(merge, &QPushButton::clicked, this, [this] { emit mergeRequested(part(), placement()); });
  connect(part_, qOverload<int>(&QSpinBox::valueChanged), this, &PartEditDialog::partChosen);
}

void PartEditDialog::setParts(int parts, const QString& source, int selected, const QString& about) {
  const QSignalBlocker quiet(part_);
  part_->setRange(0, std::max(0, parts - 1));
  if (selected >= 0) part_->setValue(selected);
  about_->setText(QString("%1 parts from the %2. %3").arg(parts).arg(source, about));
}

int PartEditDialog::part() const { return part_->value(); }

PartPlacement PartEditDialog::placement() const {
  PartPlacement p;
  for (int k = 0; k < 3; ++k) p.translation[k] = move_[k]->value(), p.rotationDegrees[k] = turn_[k]->value();
  p.scale = scale_->value();
  return p;
}

void PartEditDialog::setPlacement(const PartPlacement& p) {
  for (int k = 0; k < 3; ++k) move_[k]->setValue(p.translation[k]), turn_[k]->setValue(p.rotationDegrees[k]);
  scale_->setValue(p.scale);
}

}  // namespace plush
