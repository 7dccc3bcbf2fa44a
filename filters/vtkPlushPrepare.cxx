#include "vtkPlushPrepare.h"

#include "PolyDataConversion.h"
#include "SeamMeshData.h"
#include "mesh/Errors.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushPrepare);

void vtkPlushPrepare::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FillHoles: " << this->FillHoles << "\n";
  os << indent << "CheckSelfIntersections: " << this->CheckSelfIntersections << "\n";
  os << indent << "UnionComponents: " << this->UnionComponents << "\n";
  os << indent << "Wrap: " << this->Wrap << " (alpha " << this->WrapAlpha << ", offset " << this->WrapOffset << ")\n";
  os << indent << "Mirror: " << plush::nameOf(plush::kCentreSeamModes, this->Mirror) << "\n";
  os << indent << "SourceName: " << this->SourceName << "\n";
}

void vtkPlushPrepare::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::TriMesh raw = plush::toTriMesh(input);
  plush::PrepareOptions options;
  options.fillHoles = this->FillHoles;
  options.checkSelfIntersections = this->CheckSelfIntersections;
  options.unionComponents = this->UnionComponents;
  options.mirror = this->Mirror;
  options.wrap = this->Wrap;
  options.wrapOptions.alpha = this->WrapAlpha;
  options.wrapOptions.offset = this->WrapOffset;
  this->Wrapped = {};
  this->WrapFigures.reset();
  this->Holes = {};
  this->UnitedComponents = 0;
  this->UnionMesh = {};
  this->FilledPositions.clear();
  this->FilledFaces.clear();
  this->Flipped = 0;
  this->SurfaceFile.clear();
  this->SymmetryRefusal.clear();
  this->MirrorResidual = 0.0;
  this->MirrorPlanes = 0;
  this->Symmetric = false;
  plush::PreparedMesh prepared;
  try {
    prepared = plush::prepareMesh(raw, this->SourceName, options);
  } catch (const plush::InvalidInput&) {
    this->Report = plush::checkMesh(raw, this->SourceName, {options.fillHoles, false, options.wrap});
    throw;
  }
  this->Report = prepared.report;
  this->Holes = prepared.holes;
  this->Flipped = prepared.flippedTriangles;
  this->UnitedComponents = prepared.unitedComponents;
  this->UnionMesh = std::move(prepared.unionMesh);
  this->Wrapped = std::move(prepared.wrapped);
  this->WrapFigures = prepared.wrap;
  this->FilledPositions = std::move(prepared.filledPositions);
  this->FilledFaces = std::move(prepared.filledFaces);
  this->SurfaceFile = prepared.surfaceFile;
  this->SymmetryRefusal = prepared.symmetryRefusal;
  this->MirrorResidual = prepared.mirrorResidual;
  this->MirrorPlanes = prepared.mirrorPlanes;
  this->Symmetric = prepared.symmetry.has_value();

  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(plush::toPolyData(prepared.mesh));
  vtkNew<vtkDoubleArray> center;
  center->SetName("NormalizeCenter");
  center->SetNumberOfComponents(3);
  center->InsertNextTuple(prepared.transform.center.data());
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("NormalizeScale");
  scale->InsertNextValue(prepared.transform.scale);
  output->GetFieldData()->AddArray(center);
  output->GetFieldData()->AddArray(scale);
  if (prepared.symmetry) plush::attachMirrorSymmetry(output, *prepared.symmetry);
}
