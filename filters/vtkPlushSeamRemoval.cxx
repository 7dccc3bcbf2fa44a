#include "vtkPlushSeamRemoval.h"

#include "mesh/Errors.h"

#include "SeamMeshData.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkPlushSeamRemoval);

vtkPlushSeamRemoval::vtkPlushSeamRemoval() {
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

void vtkPlushSeamRemoval::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "H: " << this->H << "\n";
  os << indent << "MaxDistortion: " << this->MaxDistortion << "\n";
  os << indent << "KeepPartBoundaries: " << this->KeepPartBoundaries << "\n";
  os << indent << "CentreSeams: " << plush::nameOf(plush::kCentreSeamModes, this->CentreSeams) << "\n";
  os << indent << "SmoothSeams: " << this->SmoothSeams << "\n";
  os << indent << "Darts: " << this->Darts << "\n";
  os << indent << "BayCuts: " << this->BayCuts << "\n";
  os << indent << "RerouteSeams: " << this->RerouteSeams << "\n";
  os << indent << "SecondRemoval: " << this->SecondRemoval << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
  os << indent << "SeamEdits: " << this->SeamEdits.size() << "\n";
}

void vtkPlushSeamRemoval::SetSeamEdits(const std::vector<plush::SeamEdit>& edits) {
  if (edits == this->SeamEdits) return;
  this->SeamEdits = edits;
  this->Modified();
}

void vtkPlushSeamRemoval::SetSheets(const plush::LayoutOptions& sheets) {
  // A new size or fabric reruns the removal only when its width bound
  // mattered or would: the workbench's size changes stay the layout's.
  const bool rerun = !plush::fitsAlike(sheets, this->Sheets) && !this->Stage.seams.mesh.positions.empty() &&
                     plush::removalDependsOnSheets(this->Stage, sheets);
  this->Sheets = sheets;
  if (rerun) ++this->SheetsThatMatter, this->Modified();
}

void vtkPlushSeamRemoval::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::SmoothedSeamMesh candidates =
      plush::seamMeshFromPolyData(input, this->GetInputPolyData(1), "vtkPlushSeamRemoval");
  plush::PatternRequest request;
  request.extremePoints = plush::extremePointVertices(this->GetInputPolyData(2));
  request.smoothSeams = this->SmoothSeams;
  request.centreSeams = this->CentreSeams;
  if (this->CentreSeams != plush::CentreSeamMode::Off) request.symmetry = plush::mirrorSymmetryOf(input);
  request.threads = this->Threads;
  request.removal.threads = this->Threads;
  request.removal.maxAreaChange = this->H;
  request.removal.maxMeanDistortion = this->MaxDistortion;
  request.removal.openDarts = this->Darts;
  request.removal.cutBays = this->BayCuts;
  request.removal.rerouteTubeSeams = this->RerouteSeams;
  request.secondRemoval = this->SecondRemoval;
  if (this->KeepPartBoundaries) request.removal.keptKinds |= plush::kSegmentation;
  // A Cancel stops the greedy removal within a trial or two; its result is not kept.
  request.removal.stop = this->GetCancelFlag();
  request.seamEdits = this->SeamEdits;
  request.sheets = this->Sheets;
  // An edit or its undo changes only the edits: the removal without them
  // is the last one's when the candidates and the bounds are the same.
  const std::array<double, 10> key = {static_cast<double>(std::max(input->GetMTime(), this->GetInputPolyData(1)->GetMTime())),
                                      this->H, this->MaxDistortion, this->KeepPartBoundaries ? 1.0 : 0.0,
                                      static_cast<double>(this->CentreSeams), this->Darts ? 1.0 : 0.0,
                                      this->BayCuts ? 1.0 : 0.0, this->RerouteSeams ? 1.0 : 0.0,
                                      this->SecondRemoval ? 1.0 : 0.0, static_cast<double>(this->SheetsThatMatter)};
  const bool same = key == this->UneditedKey && !this->Stage.unedited.empty();
  this->Stage = plush::removeSeams(candidates, request, same ? &this->Stage : nullptr);
  this->UneditedKey = key;
  if (this->GetCancelFlag() && this->GetCancelFlag()->load()) {
    this->Stage.unedited.clear();  // stopped early: not the removal's result
    throw plush::Cancelled("cancelled in the seam removal");
  }
  const plush::SmoothedSeamMesh& seams = this->Stage.seams;
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(plush::seamMeshPolyData(seams, input));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(plush::seamEdgesPolyData(seams, seams.kinds));
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(plush::seamSegmentLines(seams, seams.kinds, request.extremePoints));
}
