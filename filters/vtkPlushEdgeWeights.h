// vtkPlushEdgeWeights: the seam-graph edge weights W = Wg^alpha Ws^beta Wc^gamma
// (core: fields/EdgeWeights.h; seed eqs. 5.1-5.8).
//
// Input port 0: the mesh with MeanCurvature (vtkPlushCurvature, or downstream
// of it). Input port 1: the same mesh with BoneIds, BoneWeights, BoneDirection,
// BoneAgreement (point data) and BoneAxes (field data): vtkPlushSkeleton's port 0.
// Two inputs keep the skeleton off the curvature branch, so neither re-runs
// when the other's parameters change.
// Output port 0: input 0 plus the bone arrays of input 1 and point data
// SeamCost (mean W of the incident edges): the mesh with every field.
// Output port 1: one line cell per mesh edge, on the mesh's points, with cell
// data Wg, Ws, Wc, W (double, in [0, 1]).
#pragma once

#include "vtkPlushAlgorithm.h"

class vtkPlushEdgeWeights : public vtkPlushAlgorithm {
 public:
  static vtkPlushEdgeWeights* New();
  vtkTypeMacro(vtkPlushEdgeWeights, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Exponent of the geodesic-length term Wg. Default 0.3.
  vtkSetClampMacro(Alpha, double, 0.0, 10.0);
  vtkGetMacro(Alpha, double);
  /// Exponent of the skeleton-direction term Ws. Default 0.3.
  vtkSetClampMacro(Beta, double, 0.0, 10.0);
  vtkGetMacro(Beta, double);
  /// Exponent of the curvature term Wc. Default 0.8.
  vtkSetClampMacro(Gamma, double, 0.0, 10.0);
  vtkGetMacro(Gamma, double);

  vtkPlushEdgeWeights(const vtkPlushEdgeWeights&) = delete;
  void operator=(const vtkPlushEdgeWeights&) = delete;

 protected:
  vtkPlushEdgeWeights();
  ~vtkPlushEdgeWeights() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;

 private:
  double Alpha = 0.3;
  double Beta = 0.3;
  double Gamma = 0.8;
};
