// ParameterPanel: the parameters a person tunes while looking (alpha, beta,
// gamma as slider and spin box, h, the extreme-point limit, segmentation,
// the seam method, the flattener and the centre seams, size, allowance). It only edits a Parameters value; the workbench runs it.
#pragma once

#include "Parameters.h"

#include <QWidget>

#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QSpinBox;
class QTimer;

namespace plush {

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  /// The panel's values on top of the parameters last set.
  Parameters parameters() const;
  /// Shows `p` without emitting edited().
  void setParameters(const Parameters& p);
  /// The params.json keys the panel edits (what the workbench remembers between runs).
  static const std::vector<std::string>& keys();

  QDoubleSpinBox* alphaBox() const { return alpha_; }

 signals:
  /// A value was edited; emitted once edits pause for 250 ms (a slider drag
  /// is one run), with the parameters before (as last set or edited) and now.
  void edited(const plush::Parameters& before, const plush::Parameters& after);

 private:
  QDoubleSpinBox* weight(const QString& name, const QString& tip, QSlider*& slider);
  void pauseEnded();
  Parameters base_;
  Parameters committed_;  // what edited() last said, or setParameters() set: the next edit's "before"
  QDoubleSpinBox *alpha_ = nullptr, *beta_ = nullptr, *gamma_ = nullptr;
  QSlider *alphaSlider_ = nullptr, *betaSlider_ = nullptr, *gammaSlider_ = nullptr;
  QDoubleSpinBox *h_ = nullptr, *maxDistortion_ = nullptr, *size_ = nullptr, *allowance_ = nullptr,
                 *fabricWidth_ = nullptr;
  QSpinBox *extremePoints_ = nullptr, *parts_ = nullptr;
  QCheckBox* segmentation_ = nullptr;
  QComboBox *method_ = nullptr, *flattener_ = nullptr, *centreSeams_ = nullptr, *segmenter_ = nullptr;
  QCheckBox* wrap_ = nullptr;
  QTimer* pause_ = nullptr;
};

}  // namespace plush
