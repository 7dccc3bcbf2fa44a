// vtkPlushFlatten: every piece flattened with length-preserving BFF, closed
// jointly across seams, at a largest extent of 300 mm (vtkPlushLayout
// scales and lays them out); a piece that fails
// after the joint closing is cut again (core: pattern/MakePattern.h flattenPieces).
//
// Input ports 0 and 1: a mesh with its final seams and its edges
// (vtkPlushSeamRemoval's ports 0 and 1; port 0 carries NormalizeCenter /
// NormalizeScale to go back to input units). Input port 2: the extreme points.
// Output port 0: the mesh with cell data PieceId. Output port 1: the flat
// pieces, each in its own coordinates, mm (PieceId, AreaDistortion), carrying
// the pattern document (vtkPlushPatternData). Output port 2: the final seams
// as lines (recuts included). GetStage() holds what the stage made.
#pragma once

#include "vtkPlushAlgorithm.h"

#include "pattern/MakePattern.h"

#include <string>

class vtkPlushFlatten : public vtkPlushAlgorithm {
 public:
  static vtkPlushFlatten* New();
  vtkTypeMacro(vtkPlushFlatten, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A piece whose area changes more than this after the joint closing is cut again. Default 0.05.
  /// Threads of the piece checks (the result does not depend on it). Default 2.
  vtkSetClampMacro(Threads, int, 1, 64);
  vtkGetMacro(Threads, int);

  vtkSetClampMacro(H, double, 1e-3, 0.5);
  vtkGetMacro(H, double);
  /// Relax every piece by the multilevel mass-spring model after the joint
  /// closing (the flattener "mass-spring"). Default off.
  vtkSetMacro(MassSpring, bool);
  vtkGetMacro(MassSpring, bool);
  /// A piece whose outline crosses itself at a bay is cut from the bay
  /// (seams/BayCut.h) before any other recut. Default off.
  vtkSetMacro(BayCuts, bool);
  vtkGetMacro(BayCuts, bool);
  /// The sheets the pattern is laid out on (vtkPlushLayout::GetOptions()): a
  /// piece too wide for their fabric is cut here. Marks the filter modified
  /// only when the new sheets could change the pattern: a piece was cut to
  /// fit, or one would not fit them (flatteningDependsOnSheets).
  void SetSheets(const plush::LayoutOptions& sheets);
  const plush::LayoutOptions& GetSheets() const { return this->Sheets; }
  /// What pattern.json calls the input, and its vertex count.
  /// (VTK's string macro would mark the filter modified on every call.)
  void SetMeshName(const std::string& name) {
    if (name != this->MeshName) this->MeshName = name, this->Modified();
  }
  const std::string& GetMeshName() const { return this->MeshName; }
  vtkSetMacro(InputVertices, int);
  vtkGetMacro(InputVertices, int);

  /// The last successful execution: the pattern, final seams, pieces.
  const plush::FlattenStage& GetStage() const { return this->Stage; }

  vtkPlushFlatten(const vtkPlushFlatten&) = delete;
  void operator=(const vtkPlushFlatten&) = delete;

 protected:
  vtkPlushFlatten();
  ~vtkPlushFlatten() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;
  bool NeedsPoints(int port) const override { return port != 2; }

 private:
  double H = 0.05;
  int Threads = 2;
  bool MassSpring = false;
  bool BayCuts = false;
  std::string MeshName = "mesh";
  int InputVertices = 0;
  plush::LayoutOptions Sheets;
  plush::FlattenStage Stage;
};
