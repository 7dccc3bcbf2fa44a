// vtkPlushPrepare: checks the mesh as read, refuses it or repairs it, orients
// it outward and normalises it to unit bounding-box diagonal (core: mesh/Prepare.h).
//
// Input: polygons as read (cell array SourceFace optional, FaceLabel optional).
// Output: triangles with
//   cell data  SourceFace (int, input face id; after hole filling see GetFilledFaces), FaceLabel (int, texture/material id)
//   point data SourceVertex (int, input vertex id; after hole filling the patches' number on, see GetFilledFaces)
//   field data NormalizeCenter (3 doubles, input units), NormalizeScale (1 double):
//              mesh = (input - center) * scale; MirrorSymmetry (SeamMeshData.h)
//              when the mesh was made symmetric about its mirror plane.
// A model of several closed components is unioned first (UnionComponents).
// A refused mesh gives an empty output and ErrorKind InvalidInputError.
#pragma once

#include "vtkPlushAlgorithm.h"

#include "mesh/Prepare.h"

class vtkPlushPrepare : public vtkPlushAlgorithm {
 public:
  static vtkPlushPrepare* New();
  vtkTypeMacro(vtkPlushPrepare, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Close open boundaries with faired patches instead of refusing the mesh. Default off.
  vtkSetMacro(FillHoles, bool);
  vtkGetMacro(FillHoles, bool);
  vtkBooleanMacro(FillHoles, bool);

  /// Report self-intersecting faces (the only check that is not linear). Default on.
  vtkSetMacro(CheckSelfIntersections, bool);
  vtkGetMacro(CheckSelfIntersections, bool);
  vtkBooleanMacro(CheckSelfIntersections, bool);

  /// Union a model of several closed components into one surface (each
  /// face's FaceLabel its component) instead of refusing it. Default on.
  vtkSetMacro(UnionComponents, bool);
  vtkGetMacro(UnionComponents, bool);

  /// Wrap any triangle soup into one closed surface (CGAL's alpha wrap,
  /// remeshed) instead of checking, unioning or filling it. Default off.
  /// WrapAlpha and WrapOffset: shares of the diagonal, 0 chooses them.
  vtkSetMacro(Wrap, bool);
  vtkGetMacro(Wrap, bool);
  vtkSetMacro(WrapAlpha, double);
  vtkGetMacro(WrapAlpha, double);
  vtkSetMacro(WrapOffset, double);
  vtkGetMacro(WrapOffset, double);

  /// Make a model with a mirror plane exactly symmetric about it (the
  /// centre seams' choice of plane: Bilateral only a plane clearly better
  /// than the others). Default Off.
  vtkSetEnumMacro(Mirror, plush::CentreSeamMode);
  vtkGetEnumMacro(Mirror, plush::CentreSeamMode);

  /// The name used in messages (the file name).
  vtkSetStdStringFromCharMacro(SourceName);
  vtkGetCharFromStdStringMacro(SourceName);

  /// The check of the last execution (valid also when the mesh was refused).
  const plush::MeshCheckReport& GetReport() const { return this->Report; }
  const plush::HoleFillResult& GetHoleFill() const { return this->Holes; }
  int GetFlippedTriangles() const { return this->Flipped; }
  /// After a union of components: how many, and the union in input
  /// coordinates (what the pattern's faces refer to); else 0 and empty.
  int GetUnitedComponents() const { return this->UnitedComponents; }
  const plush::TriMesh& GetUnionMesh() const { return this->UnionMesh; }
  /// After a wrap: the wrapped surface in input coordinates (what the
  /// pattern's faces refer to, as wrapped.obj, unless it was then made
  /// symmetric) and what the wrap did; else empty.
  const plush::TriMesh& GetWrapped() const { return this->Wrapped; }
  const std::optional<plush::WrapFigures>& GetWrapFigures() const { return this->WrapFigures; }
  /// After hole filling: the closed surface in input coordinates, the
  /// input's vertices and faces, then the patches' (what the pattern's faces
  /// and vertices refer to, as filled.obj); else empty.
  const std::vector<Eigen::Vector3d>& GetFilledPositions() const { return this->FilledPositions; }
  const std::vector<std::vector<int>>& GetFilledFaces() const { return this->FilledFaces; }
  /// The file the surface of GetFilledFaces is written to: "filled.obj",
  /// "symmetric.obj" (made symmetric: then positions and polygons are the
  /// symmetric surface's), or empty.
  const std::string& GetSurfaceFile() const { return this->SurfaceFile; }
  /// With Mirror: the plane's residual (mean mirror error over the
  /// diagonal), the planes as good as the best, and, when the mesh was not
  /// made symmetric though it has a plane, why not.
  double GetMirrorResidual() const { return this->MirrorResidual; }
  int GetMirrorPlanes() const { return this->MirrorPlanes; }
  bool GetSymmetric() const { return this->Symmetric; }
  const std::string& GetSymmetryRefusal() const { return this->SymmetryRefusal; }

  vtkPlushPrepare(const vtkPlushPrepare&) = delete;
  void operator=(const vtkPlushPrepare&) = delete;

 protected:
  vtkPlushPrepare() = default;
  ~vtkPlushPrepare() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;
  bool SkipsEmptyInput() const override { return false; }  // an empty mesh is refused with a message

 private:
  bool FillHoles = false;
  bool CheckSelfIntersections = true;
  bool UnionComponents = true;
  bool Wrap = false;
  double WrapAlpha = 0.0, WrapOffset = 0.0;
  plush::TriMesh Wrapped;
  std::optional<plush::WrapFigures> WrapFigures;
  plush::CentreSeamMode Mirror = plush::CentreSeamMode::Off;
  std::string SurfaceFile, SymmetryRefusal;
  double MirrorResidual = 0.0;
  int MirrorPlanes = 0;
  bool Symmetric = false;
  int UnitedComponents = 0;
  plush::TriMesh UnionMesh;
  std::vector<Eigen::Vector3d> FilledPositions;
  std::vector<std::vector<int>> FilledFaces;
  std::string SourceName = "mesh";
  plush::MeshCheckReport Report;
  plush::HoleFillResult Holes;
  int Flipped = 0;
};
