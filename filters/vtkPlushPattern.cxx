#include "vtkPlushPattern.h"

#include "PatternExport.h"
#include "PolyDataConversion.h"
#include "mesh/Errors.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkPlushPattern);

vtkPlushPattern::vtkPlushPattern() {
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(4);
}

void vtkPlushPattern::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "H: " << this->H << "\n";
  os << indent << "MaxDistortion: " << this->MaxDistortion << "\n";
  os << indent << "SizeMm: " << this->SizeMm << "\n";
  os << indent << "FabricWidthMm: " << this->FabricWidthMm << "\n";
  os << indent << "SmoothSeams: " << this->SmoothSeams << "\n";
  os << indent << "Segmentation: " << this->Segmentation << " (" << this->SegmentationClusters << " clusters, smoothing "
     << this->SegmentationSmoothing << ")\n";
  os << indent << "Threads: " << this->Threads << "\n";
}

void vtkPlushPattern::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const char* stage = "vtkPlushPattern";
  const plush::TriMesh mesh = plush::toTriMesh(input);
  vtkPolyData* edges = this->GetInputPolyData(1);
  vtkPolyData* extremes = this->GetInputPolyData(2);
  vtkDataArray* w = edges ? edges->GetCellData()->GetArray("W") : nullptr;
  if (!w) throw plush::SolverFailure(std::string(stage) + ": input 1 must be the edges with cell data W");
  vtkDataArray* extremeVertex = extremes ? extremes->GetPointData()->GetArray("MeshVertex") : nullptr;
  if (!extremeVertex) throw plush::SolverFailure(std::string(stage) + ": input 2 must be the extreme points with MeshVertex");

  plush::PatternRequest request;
  request.mesh = &mesh;
  vtkDataArray* center = input->GetFieldData()->GetArray("NormalizeCenter");
  vtkDataArray* scale = input->GetFieldData()->GetArray("NormalizeScale");
  if (center && scale) {
    request.transform.center = Eigen::Vector3d(center->GetComponent(0, 0), center->GetComponent(0, 1), center->GetComponent(0, 2));
    request.transform.scale = scale->GetTuple1(0);
  }
  request.w.resize(w->GetNumberOfTuples());
  for (vtkIdType e = 0; e < w->GetNumberOfTuples(); ++e) request.w[e] = w->GetTuple1(e);
  for (vtkIdType i = 0; i < extremeVertex->GetNumberOfTuples(); ++i)
    request.extremePoints.push_back(static_cast<int>(extremeVertex->GetTuple1(i)));
  request.meshName = this->MeshName;
  request.inputVertices = this->InputVertices;
  for (int f : mesh.sourceFace) request.inputFaces = std::max(request.inputFaces, f + 1);
  request.threads = this->Threads;
  request.removal.threads = this->Threads;
  request.removal.maxAreaChange = this->H;
  request.removal.maxMeanDistortion = this->MaxDistortion;
  request.smoothSeams = this->SmoothSeams;
  request.segmentation = this->Segmentation;
  request.segmentationClusters = this->SegmentationClusters;
  request.segmentationSmoothing = this->SegmentationSmoothing;
  request.layout.targetSizeMm = this->SizeMm;
  request.layout.fabricWidthMm = this->FabricWidthMm;
  this->Result = plush::makePattern(request);

  const auto pieces = plush::piecesOnMesh(this->Result.seamMesh, this->Result.seamMeshPiece);
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(plush::seamLines(pieces, this->Result.seamMeshKinds));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(pieces);
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(plush::placedPieces(this->Result.pattern));
  vtkPolyData::GetData(outputVector, 3)->ShallowCopy(plush::seamLines(input, this->Result.candidateKinds));
}
