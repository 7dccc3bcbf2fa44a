// vtkPlushSkeleton: curve skeleton, straight bones and vertex-bone weights
// (core: fields/Skeleton.h).
//
// Input: prepared mesh. Output port 0: the input plus
//   point data BoneIds (int, 4 components, -1 unused), BoneWeights (double, 4,
//              sum 1), BoneDirection (double, 3, unit structure-tensor average
//              of the vertex's bone axes), BoneAgreement (double, sum w |cos phi|)
//   field data BoneAxes (double, 3 components, one tuple per bone)
// Output port 1: the bones as polylines through the skeleton nodes, with
//   cell data BoneId (int) and point data Leaf (int, 1 at skeleton nodes of degree 1).
#pragma once

#include "vtkPlushAlgorithm.h"

class vtkPlushSkeleton : public vtkPlushAlgorithm {
 public:
  static vtkPlushSkeleton* New();
  vtkTypeMacro(vtkPlushSkeleton, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Douglas-Peucker tolerance splitting bent chains, fraction of the diagonal. Default 0.02.
  vtkSetClampMacro(BoneTolerance, double, 1e-4, 1.0);
  vtkGetMacro(BoneTolerance, double);

  /// Diffusion length of the vertex-bone weights, fraction of the diagonal. Default 0.03.
  vtkSetClampMacro(BoneSmoothing, double, 1e-4, 1.0);
  vtkGetMacro(BoneSmoothing, double);

  vtkPlushSkeleton(const vtkPlushSkeleton&) = delete;
  void operator=(const vtkPlushSkeleton&) = delete;

 protected:
  vtkPlushSkeleton();
  ~vtkPlushSkeleton() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;

 private:
  double BoneTolerance = 0.02;
  double BoneSmoothing = 0.03;
};
