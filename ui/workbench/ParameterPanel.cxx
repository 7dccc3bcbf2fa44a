#include "ParameterPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>

#include <cmath>

namespace plush {

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  pause_ = new QTimer(this);
  pause_->setSingleShot(true);
  pause_->setInterval(250);
  connect(pause_, &QTimer::timeout, this, &ParameterPanel::pauseEnded);
  auto* form = new QFormLayout(this);
  auto row = [&](const QString& name, QDoubleSpinBox* box, QSlider* slider) {
    auto* line = new QHBoxLayout;
    line->addWidget(slider, 1);
    line->addWidget(box);
    form->addRow(name, line);
  };
  alpha_ = weight("alpha", "exponent of Wg, the edge length term", alphaSlider_);
  row("alpha", alpha_, alphaSlider_);
  beta_ = weight("beta", "exponent of Ws, the skeleton direction term", betaSlider_);
  row("beta", beta_, betaSlider_);
  gamma_ = weight("gamma", "exponent of Wc, the curvature term", gammaSlider_);
  row("gamma", gamma_, gammaSlider_);
  auto edited = [this] { pause_->start(); };
  auto number = [&](double lo, double hi, double step, int decimals, const QString& tip) {
    auto* box = new QDoubleSpinBox;
    box->setRange(lo, hi);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setToolTip(tip);
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, edited);
    return box;
  };
  h_ = number(0.005, 0.3, 0.005, 3, "largest area change |A2D - A3D| / A3D of a piece");
  form->addRow("h", h_);
  maxDistortion_ = number(0.01, 0.5, 0.005, 3,
                          "largest area-weighted mean |a2D / a3D - 1| over a piece's triangles: the local stretch "
                          "the fabric takes up (higher: fewer, larger pieces)");
  maxDistortion_->setObjectName("maxDistortion");
  form->addRow("max distortion", maxDistortion_);
  extremePoints_ = new QSpinBox;
  extremePoints_->setRange(0, 48);
  extremePoints_->setSpecialValueText("sqrt(V)");
  extremePoints_->setToolTip("at most this many extreme points (0: sqrt of the vertex count)");
  connect(extremePoints_, qOverload<int>(&QSpinBox::valueChanged), this, edited);
  form->addRow("extreme points", extremePoints_);
  segmentation_ = new QCheckBox("part boundaries as seams");
  connect(segmentation_, &QCheckBox::toggled, this, edited);
  form->addRow("segmentation", segmentation_);
  parts_ = new QSpinBox;
  parts_->setRange(1, 50);
  connect(parts_, qOverload<int>(&QSpinBox::valueChanged), this, edited);
  form->addRow("segmentation parts", parts_);
  auto choice = [&](const std::vector<std::string>& names, const QString& tip) {
    auto* box = new QComboBox;
    for (const std::string& name : names) box->addItem(QString::fromStdString(name));
    box->setToolTip(tip);
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this, edited);
    return box;
  };
  method_ = choice(namesOf(kSeamMethods),
                   "appearance: the seed's seams under W, greedy removal; template: each part given the seams of its "
                   "most similar template (Edit > Choose a template picks another)");
  method_->setObjectName("method");
  form->addRow("seam method", method_);
  segmenter_ = choice(namesOf(kSegmenters),
                      "where the parts of a model without face labels come from: sdf, the shape diameter function "
                      "split at creases; learned, the point network trained on generated toys (it also finds parts "
                      "that meet without a crease); the graph cut refines both");
  segmenter_->setObjectName("segmenter");
  form->addRow("segmenter", segmenter_);
  flattener_ = choice(namesOf(kFlatteners),
                      "length-preserving: Boundary First Flattening; mass-spring: the same, relaxed by a multilevel "
                      "mass-spring model");
  flattener_->setObjectName("flattener");
  form->addRow("flattener", flattener_);
  centreSeams_ = choice(namesOf(kCentreSeamModes),
                        "centre-front and centre-back seams on the mirror plane, kept: bilateral on a toy with one "
                        "mirror plane better than the others (an animal's left to right), on for any mirror plane, off");
  centreSeams_->setObjectName("centreSeams");
  form->addRow("centre seams", centreSeams_);
  wrap_ = new QCheckBox("wrap into a closed surface");
  wrap_->setObjectName("wrap");
  wrap_->setToolTip("wrap any triangle soup (holes, non-manifold or degenerate faces, overlapping parts) into one "
                    "closed surface with CGAL's alpha wrap, and pattern that (wrapped.obj)");
  connect(wrap_, &QCheckBox::toggled, this, edited);
  form->addRow("mesh", wrap_);
  size_ = number(10, 10000, 10, 0, "largest extent of the sewn toy, mm");
  size_->setSuffix(" mm");
  size_->setObjectName("size");
  form->addRow("size", size_);
  allowance_ = number(0, 50, 1, 1, "seam allowance, mm (0: none)");
  allowance_->setSuffix(" mm");
  form->addRow("allowance", allowance_);
  fabricWidth_ = number(100, 10000, 10, 0,
                        "fabric width the pieces are nested on, mm; when it takes the toy across, no piece is left "
                        "wider than it");
  fabricWidth_->setSuffix(" mm");
  fabricWidth_->setObjectName("fabricWidth");
  form->addRow("fabric width", fabricWidth_);
  setParameters(Parameters{});
}

const std::vector<std::string>& ParameterPanel::keys() {
  static const std::vector<std::string> edited = {
      "alpha",  "beta",      "gamma",        "h",         "max_distortion", "max_extreme_points", "segmentation",
      "segmentation_clusters", "method", "segmenter", "flattener", "centre_seams", "size_mm", "allowance_mm", "fabric_width_mm"};
  return edited;
}

void ParameterPanel::pauseEnded() {
  const Parameters before = committed_;
  committed_ = parameters();
  emit edited(before, committed_);
}

QDoubleSpinBox* ParameterPanel::weight(const QString& name, const QString& tip, QSlider*& slider) {
  auto* box = new QDoubleSpinBox;
  box->setRange(0.0, 2.0);
  box->setSingleStep(0.05);
  box->setDecimals(2);
  box->setToolTip(tip);
  box->setObjectName(name);
  slider = new QSlider(Qt::Horizontal);
  slider->setRange(0, 200);
  slider->setToolTip(tip);
  QSlider* s = slider;
  connect(s, &QSlider::valueChanged, box, [box](int v) {
    if (std::lround(box->value() * 100) != v) box->setValue(v / 100.0);
  });
  connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, s](double v) {
    const QSignalBlocker block(s);
    s->setValue(static_cast<int>(std::lround(v * 100)));
    pause_->start();
  });
  return box;
}

Parameters ParameterPanel::parameters() const {
  Parameters p = base_;
  p.alpha = alpha_->value();
  p.beta = beta_->value();
  p.gamma = gamma_->value();
  p.h = h_->value();
  p.maxDistortion = maxDistortion_->value();
  p.maxExtremePoints = extremePoints_->value();
  p.segmentation = segmentation_->isChecked();
  p.segmentationClusters = parts_->value();
  valueOf(kSeamMethods, method_->currentText().toStdString(), p.method);
  valueOf(kFlatteners, flattener_->currentText().toStdString(), p.flattener);
  valueOf(kSegmenters, segmenter_->currentText().toStdString(), p.segmenter);
  valueOf(kCentreSeamModes, centreSeams_->currentText().toStdString(), p.centreSeams);
  p.wrap = wrap_->isChecked();
  p.sizeMm = size_->value();
  p.allowanceMm = allowance_->value();
  p.fabricWidthMm = fabricWidth_->value();
  return p;
}

void ParameterPanel::setParameters(const Parameters& p) {
  base_ = p;
  const std::initializer_list<QWidget*> inputs = {alpha_,         beta_,       gamma_,        alphaSlider_, betaSlider_,
                                                  gammaSlider_,   h_,          maxDistortion_, extremePoints_,
                                                  segmentation_, parts_,      method_,       segmenter_,   flattener_,   centreSeams_,
                                                  wrap_,          size_,          allowance_,  fabricWidth_};
  for (QWidget* w : inputs) w->blockSignals(true);
  alpha_->setValue(p.alpha), alphaSlider_->setValue(static_cast<int>(std::lround(p.alpha * 100)));
  beta_->setValue(p.beta), betaSlider_->setValue(static_cast<int>(std::lround(p.beta * 100)));
  gamma_->setValue(p.gamma), gammaSlider_->setValue(static_cast<int>(std::lround(p.gamma * 100)));
  h_->setValue(p.h);
  extremePoints_->setValue(p.maxExtremePoints);
  segmentation_->setChecked(p.segmentation);
  parts_->setValue(p.segmentationClusters);
  method_->setCurrentText(nameOf(kSeamMethods, p.method));
  flattener_->setCurrentText(nameOf(kFlatteners, p.flattener));
  segmenter_->setCurrentText(nameOf(kSegmenters, p.segmenter));
  centreSeams_->setCurrentText(nameOf(kCentreSeamModes, p.centreSeams));
  wrap_->setChecked(p.wrap);
  size_->setValue(p.sizeMm);
  allowance_->setValue(p.allowanceMm);
  maxDistortion_->setValue(p.maxDistortion);
  fabricWidth_->setValue(p.fabricWidthMm);
  for (QWidget* w : inputs) w->blockSignals(false);
  pause_->stop();  // an edit still waiting is overwritten by `p`
  committed_ = parameters();
}

}  // namespace plush
