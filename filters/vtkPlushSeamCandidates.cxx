#include "vtkPlushSeamCandidates.h"

#include "PolyDataConversion.h"
#include "SeamMeshData.h"
#include "Parameters.h"
#include "mesh/Errors.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushSeamCandidates);

vtkPlushSeamCandidates::vtkPlushSeamCandidates() {
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

void vtkPlushSeamCandidates::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SmoothSeams: " << this->SmoothSeams << "\n";
  os << indent << "StructuralSeams: " << this->StructuralSeams << "\n";
  os << indent << "Segmentation: " << this->Segmentation << " (" << this->SegmentationClusters << " clusters, smoothing "
     << this->SegmentationSmoothing << (this->RefineParts ? ", refined" : "") << ")\n";
  os << indent << "Method: " << plush::nameOf(plush::kSeamMethods, this->Method) << " (templates \"" << this->TemplatesDir
     << "\", choices \"" << this->TemplateChoices << "\")\n";
  os << indent << "Threads: " << this->Threads << "\n";
}

void vtkPlushSeamCandidates::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const char* stage = "vtkPlushSeamCandidates";
  const plush::TriMesh mesh = plush::toTriMesh(input);
  vtkPolyData* edges = this->GetInputPolyData(1);
  vtkDataArray* w = edges ? edges->GetCellData()->GetArray("W") : nullptr;
  if (!w) throw plush::SolverFailure(std::string(stage) + ": input 1 must be the edges with cell data W");
  plush::PatternRequest request;
  request.mesh = &mesh;
  request.w.resize(w->GetNumberOfTuples());
  for (vtkIdType e = 0; e < w->GetNumberOfTuples(); ++e) request.w[e] = w->GetTuple1(e);
  request.extremePoints = plush::extremePointVertices(this->GetInputPolyData(2));
  request.smoothSeams = this->SmoothSeams;
  request.structuralSeams = this->StructuralSeams;
  request.segmentation = this->Segmentation;
  request.segmentationClusters = this->SegmentationClusters;
  request.refineParts = this->RefineParts;
  request.segmentationSmoothing = this->SegmentationSmoothing;
  request.threads = this->Threads;
  request.method = this->Method;
  if (this->Method == plush::SeamMethod::Template) {
    request.templates = plush::loadTemplateLibrary(this->TemplatesDir);
    request.templateChoices = plush::parseTemplateChoices(this->TemplateChoices, "template choices");
  }
  this->Stage = plush::findSeamCandidates(request);
  const plush::SmoothedSeamMesh& seams = this->Stage.seams;
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(plush::seamMeshPolyData(seams, input));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(plush::seamEdgesPolyData(seams, seams.kinds));
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(plush::seamSegmentLines(seams, seams.kinds, request.extremePoints));
}
