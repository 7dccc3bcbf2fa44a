#include "vtkPlushFlatten.h"

#include "PatternExport.h"
#include "SeamMeshData.h"
#include "vtkPlushPatternData.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkPlushFlatten);

vtkPlushFlatten::vtkPlushFlatten() {
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

void vtkPlushFlatten::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "H: " << this->H << "\n";
  os << indent << "MeshName: " << this->MeshName << "\n";
  os << indent << "InputVertices: " << this->InputVertices << "\n";
}

void vtkPlushFlatten::SetSheets(const plush::LayoutOptions& sheets) {
  // Only when a piece was cut to fit or would be (see vtkPlushSeamRemoval).
  const bool rerun = !plush::fitsAlike(sheets, this->Sheets) && !this->Stage.pattern.pieces.empty() &&
                     plush::flatteningDependsOnSheets(this->Stage, sheets);
  this->Sheets = sheets;
  if (rerun) this->Modified();
}

void vtkPlushFlatten::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::SmoothedSeamMesh seams = plush::seamMeshFromPolyData(input, this->GetInputPolyData(1), "vtkPlushFlatten");
  plush::PatternRequest request;
  vtkDataArray* center = input->GetFieldData()->GetArray("NormalizeCenter");
  vtkDataArray* scale = input->GetFieldData()->GetArray("NormalizeScale");
  if (center && scale) {
    request.transform.center = Eigen::Vector3d(center->GetComponent(0, 0), center->GetComponent(0, 1), center->GetComponent(0, 2));
    request.transform.scale = scale->GetTuple1(0);
  }
  request.extremePoints = plush::extremePointVertices(this->GetInputPolyData(2));
  request.meshName = this->MeshName;
  request.inputVertices = this->InputVertices;
  for (int f : seams.mesh.sourceFace) request.inputFaces = std::max(request.inputFaces, f + 1);
  request.removal.maxAreaChange = this->H;
  request.threads = this->Threads;
  request.removal.threads = this->Threads;
  request.layout.massSpring = this->MassSpring;
  request.removal.cutBays = this->BayCuts;
  request.sheets = this->Sheets;
  request.symmetry = plush::mirrorSymmetryOf(input);
  this->Stage = plush::flattenPieces(seams, request);
  const plush::SmoothedSeamMesh& cut = plush::flattenedSeams(this->Stage, seams);
  const auto pieces = plush::piecesOnMesh(cut.mesh, this->Stage.facePiece);
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(pieces);
  vtkPolyData* flat = vtkPolyData::GetData(outputVector, 1);
  flat->ShallowCopy(plush::placedPieces(this->Stage.pattern));
  vtkPlushPatternData::Attach(flat, this->Stage.pattern);
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(plush::seamSegmentLines(cut, this->Stage.kinds, request.extremePoints, &this->Stage.facePiece));
}
