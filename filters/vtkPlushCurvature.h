// vtkPlushCurvature: mean and Gaussian curvature (core: fields/Curvature.h).
//
// Input: prepared mesh (vtkPlushPrepare). Output: the input plus point data
//   MeanCurvature     (double, 1/length, positive where convex)
//   GaussianCurvature (double, 1/length^2)
// in the normalised units of the prepared mesh (unit bounding-box diagonal).
#pragma once

#include "vtkPlushAlgorithm.h"

class vtkPlushCurvature : public vtkPlushAlgorithm {
 public:
  static vtkPlushCurvature* New();
  vtkTypeMacro(vtkPlushCurvature, vtkPlushAlgorithm);

  vtkPlushCurvature(const vtkPlushCurvature&) = delete;
  void operator=(const vtkPlushCurvature&) = delete;

 protected:
  vtkPlushCurvature() = default;
  ~vtkPlushCurvature() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;
};
