#include "vtkPlushLayout.h"

#include "PatternExport.h"
#include "vtkPlushPatternData.h"

#include "mesh/Errors.h"
#include "pattern/PatternDrawing.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushLayout);

vtkPlushLayout::vtkPlushLayout() { this->SetNumberOfOutputPorts(3); }

void vtkPlushLayout::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SizeMm: " << this->SizeMm << "\n";
  os << indent << "HeightMm: " << this->HeightMm << "\n";
  os << indent << "Up: " << this->Up[0] << " " << this->Up[1] << " " << this->Up[2] << "\n";
  os << indent << "GrainAxis: " << this->GrainAxis[0] << " " << this->GrainAxis[1] << " " << this->GrainAxis[2] << "\n";
  os << indent << "AllowanceMm: " << this->AllowanceMm << "\n";
  os << indent << "NotchSpacingMm: " << this->NotchSpacingMm << "\n";
  os << indent << "FabricWidthMm: " << this->FabricWidthMm << "\n";
  os << indent << "Rotations: " << plush::nameOf(plush::kNestRotations, this->Rotations) << "\n";
  os << indent << "PageWidthMm: " << this->PageWidthMm << "\n";
}

namespace {

vtkSmartPointer<vtkPolyData> drawingTexts(const plush::PatternDrawing& drawing) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkStringArray> text, kind;
  vtkNew<vtkDoubleArray> height;
  text->SetName("Label");
  kind->SetName("LabelKind");
  height->SetName("LabelHeight");
  for (const auto& piece : drawing.pieces)
    for (const auto& t : piece.texts) {
      const vtkIdType id = points->InsertNextPoint(t.at.x(), t.at.y(), 0.0);
      vertices->InsertNextCell(1, &id);
      text->InsertNextValue(t.text);
      kind->InsertNextValue(t.kind);
      height->InsertNextValue(t.heightMm);
    }
  out->SetPoints(points);
  out->SetVerts(vertices);
  out->GetPointData()->AddArray(text);
  out->GetPointData()->AddArray(kind);
  out->GetPointData()->AddArray(height);
  return out;
}

}  // namespace

plush::LayoutOptions vtkPlushLayout::GetOptions() const {
  plush::LayoutOptions options;
  options.sizeMm = this->SizeMm;
  options.heightMm = this->HeightMm;
  options.up = Eigen::Vector3d(this->Up[0], this->Up[1], this->Up[2]);
  options.grainAxis = Eigen::Vector3d(this->GrainAxis[0], this->GrainAxis[1], this->GrainAxis[2]);
  options.allowanceMm = this->AllowanceMm;
  options.notchSpacingMm = this->NotchSpacingMm;
  options.fabricWidthMm = this->FabricWidthMm;
  options.rotations = this->Rotations;
  options.pageWidthMm = this->PageWidthMm;
  return options;
}

void vtkPlushLayout::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::Pattern* carried = vtkPlushPatternData::Find(input);
  if (!carried)
    throw plush::InvalidInput("vtkPlushLayout: input 0 carries no pattern (vtkPlushFlatten's port 1 does)");
  plush::Pattern pattern = *carried;
  plush::layoutPattern(pattern, this->GetOptions());
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(plush::placedPieces(pattern));
  const plush::PatternDrawing drawing = plush::fabricDrawing(pattern);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(plush::drawingLines(drawing));
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(drawingTexts(drawing));
  this->Pattern = std::move(pattern);
}
