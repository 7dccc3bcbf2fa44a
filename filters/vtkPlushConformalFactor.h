// vtkPlushConformalFactor: conformal factor and extreme points
// (core: fields/ConformalFactor.h, fields/ExtremePoints.h).
//
// Input: prepared mesh. Output port 0: the input plus point data
//   ConformalFactor (double, dimensionless log scale; minima at protrusion tips)
//   ExtremePoint    (int, 1 at an extreme point, 0 elsewhere)
//   ExtremeKind     (int, -1 minimum = protrusion tip, +1 maximum, 0 none)
// Output port 1: the extreme points as vertices, with point data
//   ConformalFactor, ExtremeKind and MeshVertex (int, vertex id on port 0).
#pragma once

#include "vtkPlushAlgorithm.h"

class vtkPlushConformalFactor : public vtkPlushAlgorithm {
 public:
  static vtkPlushConformalFactor* New();
  vtkTypeMacro(vtkPlushConformalFactor, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// At most this many extreme points, strongest first; 0 means sqrt(|V|), at most 48. Default 0.
  vtkSetClampMacro(MaxExtremePoints, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxExtremePoints, int);

  /// Extrema with |u| below this are ignored. Default 0.05.
  vtkSetClampMacro(MinMagnitude, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinMagnitude, double);

  vtkPlushConformalFactor(const vtkPlushConformalFactor&) = delete;
  void operator=(const vtkPlushConformalFactor&) = delete;

 protected:
  vtkPlushConformalFactor();
  ~vtkPlushConformalFactor() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;

 private:
  int MaxExtremePoints = 0;
  double MinMagnitude = 0.05;
};
