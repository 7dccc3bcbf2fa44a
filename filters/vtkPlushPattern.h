// vtkPlushPattern: the second half of the pipeline (DESIGN.md section 4, "Seam
// candidates" to "Flatten") as one filter around plush::makePattern: seam
// candidates, smoothing, greedy removal, flattening and layout.
//
// Input port 0: the mesh with every field (vtkPlushEdgeWeights' port 0; it
// carries SourceFace, FaceLabel, SourceVertex and the NormalizeCenter /
// NormalizeScale field data). Input port 1: one line per mesh edge with cell
// data W (vtkPlushEdgeWeights' port 1). Input port 2: the extreme points with
// point data MeshVertex (vtkPlushConformalFactor's port 1).
// Output port 0: the final seams as lines on the refined mesh (SeamType).
// Output port 1: the refined mesh with cell data PieceId. Output port 2: the
// flat pieces as placed, in mm (PieceId, AreaDistortion). Output port 3: the
// candidate seams on the input mesh. GetResult() holds the pattern document.
//
// As a filter, a change of alpha, beta or gamma re-runs EdgeWeights and this
// stage only; a change of h or the size re-runs this stage only.
#pragma once

#include "vtkPlushAlgorithm.h"

#include "pattern/MakePattern.h"

#include <string>

class vtkPlushPattern : public vtkPlushAlgorithm {
 public:
  static vtkPlushPattern* New();
  vtkTypeMacro(vtkPlushPattern, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Largest area change of a flattened piece. Default 0.05.
  vtkSetClampMacro(H, double, 1e-3, 0.5);
  vtkGetMacro(H, double);
  /// Largest mean local area distortion of a piece. Default 0.10.
  vtkSetClampMacro(MaxDistortion, double, 1e-3, 0.5);
  vtkGetMacro(MaxDistortion, double);
  /// Largest extent of the sewn toy, mm. Default 300.
  vtkSetClampMacro(SizeMm, double, 10.0, 10000.0);
  vtkGetMacro(SizeMm, double);
  /// Fabric width for placing the pieces, mm. Default 1100.
  vtkSetClampMacro(FabricWidthMm, double, 100.0, 10000.0);
  vtkGetMacro(FabricWidthMm, double);
  /// Straighten the final seams and refine the mesh along them. Default on.
  vtkSetMacro(SmoothSeams, bool);
  vtkGetMacro(SmoothSeams, bool);
  /// Part boundaries (SDF segmentation) as candidates. Default off.
  vtkSetMacro(Segmentation, bool);
  vtkGetMacro(Segmentation, bool);
  vtkSetClampMacro(SegmentationClusters, int, 1, 50);
  vtkGetMacro(SegmentationClusters, int);
  vtkSetClampMacro(SegmentationSmoothing, double, 0.0, 1.0);
  vtkGetMacro(SegmentationSmoothing, double);
  /// Threads for the piece checks (the result does not depend on it). Default 2.
  vtkSetClampMacro(Threads, int, 1, 64);
  vtkGetMacro(Threads, int);
  /// What pattern.json calls the input, and its vertex count.
  /// (VTK's string macro would mark the filter modified on every call.)
  void SetMeshName(const std::string& name) {
    if (name != this->MeshName) this->MeshName = name, this->Modified();
  }
  const std::string& GetMeshName() const { return this->MeshName; }
  vtkSetMacro(InputVertices, int);
  vtkGetMacro(InputVertices, int);

  /// The pattern of the last successful execution.
  const plush::PatternResult& GetResult() const { return this->Result; }

  vtkPlushPattern(const vtkPlushPattern&) = delete;
  void operator=(const vtkPlushPattern&) = delete;

 protected:
  vtkPlushPattern();
  ~vtkPlushPattern() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;
  bool NeedsPoints(int port) const override { return port != 2; }  // a sphere has no extreme points

 private:
  double H = 0.05;
  double MaxDistortion = 0.10;
  double SizeMm = 300.0;
  double FabricWidthMm = 1100.0;
  bool SmoothSeams = true;
  bool Segmentation = false;
  int SegmentationClusters = 5;
  double SegmentationSmoothing = 0.26;
  int Threads = 2;
  std::string MeshName = "mesh";
  int InputVertices = 0;
  plush::PatternResult Result;
};
