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

namespace {

// FNV-1a over the mesh's positions, triangles and face labels (the template
// method's parts are its labels): the same mesh, to the bit.
std::uint64_t meshDigest(const plush::TriMesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  for (const Eigen::Vector3d& p : mesh.positions) mix(p.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) mix(t.data(), 3 * sizeof(int));
  if (!mesh.faceLabel.empty()) mix(mesh.faceLabel.data(), mesh.faceLabel.size() * sizeof(int));
  return h;
}

}  // namespace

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
  os << indent << "PartSides: " << this->PartSides << "\n";
  os << indent << "Segmenter: " << plush::nameOf(plush::kSegmenters, this->Segmenter) << "\n";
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
  request.partSides = this->PartSides;
  request.symmetry = plush::mirrorSymmetryOf(input);
  request.segmenter = this->Segmenter;
  request.segmentationSmoothing = this->SegmentationSmoothing;
  request.threads = this->Threads;
  request.method = this->Method;
  if (this->Method == plush::SeamMethod::Template) {
    request.templates = plush::loadTemplateLibrary(this->TemplatesDir);
    request.templateChoices = plush::parseTemplateChoices(this->TemplateChoices, "template choices");
  }
  // The parts depend on the mesh and the segmentation's options, not on W:
  // a change of alpha, beta or gamma takes them from the last run.
  const PartsKey key{meshDigest(mesh), this->Method == plush::SeamMethod::Template, this->Segmentation,
                     this->SegmentationClusters, this->SegmentationSmoothing, this->RefineParts, this->Segmenter};
  this->PartsReused = key == this->LastPartsKey && !this->Stage.facePart.empty();
  if (this->PartsReused) request.facePart = this->Stage.facePart;
  this->Stage = plush::findSeamCandidates(request);
  this->LastPartsKey = key;
  const plush::SmoothedSeamMesh& seams = this->Stage.seams;
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(plush::seamMeshPolyData(seams, input));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(plush::seamEdgesPolyData(seams, seams.kinds));
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(plush::seamSegmentLines(seams, seams.kinds, request.extremePoints));
}
