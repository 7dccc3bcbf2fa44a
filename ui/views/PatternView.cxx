#include "PatternView.h"

#include "FieldView.h"
#include "SeamsView.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLabeledDataMapper.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace plush {

vtkSmartPointer<vtkRenderer> makePatternView(vtkPolyData* pieces, vtkPolyData* lines, vtkPolyData* texts,
                                             const PatternViewOptions& options) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1, 1, 1);
  if (!pieces || pieces->GetNumberOfPoints() == 0) return renderer;

  auto coloured = vtkSmartPointer<vtkPolyData>::New();
  coloured->ShallowCopy(pieces);
  vtkNew<vtkPolyDataMapper> pieceMapper;
  pieceMapper->SetInputData(coloured);
  vtkDataArray* distortion = pieces->GetCellData()->GetArray("AreaDistortion");
  if (options.byDistortion && distortion) {
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.667, 0.0);  // blue shrunk, red stretched
    lut->SetTableRange(0.9, 1.1);
    lut->Build();
    pieceMapper->SetScalarModeToUseCellFieldData();
    pieceMapper->SelectColorArray("AreaDistortion");
    pieceMapper->SetLookupTable(lut);
    pieceMapper->SetScalarRange(0.9, 1.1);
    pieceMapper->SetUseLookupTableScalarRange(true);
    auto bar = makeScalarBar(lut, "AreaDistortion");
    renderer->AddActor2D(bar);
  } else {
    vtkDataArray* piece = pieces->GetCellData()->GetArray("PieceId");
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    for (vtkIdType c = 0; c < pieces->GetNumberOfCells(); ++c) {
      const int id = piece ? static_cast<int>(piece->GetComponent(c, 0)) : 0;
      double rgb[3];
      pieceColour(id, rgb);
      // A selected piece stands out; the others fade towards white.
      const double fade = options.highlightPiece < 0 || options.highlightPiece == id ? 0.0 : 0.6;
      colours->InsertNextTuple3(255 * (rgb[0] + fade * (1 - rgb[0])), 255 * (rgb[1] + fade * (1 - rgb[1])),
                                255 * (rgb[2] + fade * (1 - rgb[2])));
    }
    coloured->GetCellData()->SetScalars(colours);
    pieceMapper->SetScalarModeToUseCellData();
    pieceMapper->SetColorModeToDirectScalars();
  }
  vtkNew<vtkActor> piecesActor;
  piecesActor->SetMapper(pieceMapper);
  renderer->AddActor(piecesActor);

  if (lines && lines->GetNumberOfCells() > 0) {
    auto withColours = vtkSmartPointer<vtkPolyData>::New();
    withColours->ShallowCopy(lines);
    vtkDataArray* kind = lines->GetCellData()->GetArray("LineKind");
    vtkNew<vtkUnsignedCharArray> rgbs;
    rgbs->SetNumberOfComponents(3);
    for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
      const int k = kind ? static_cast<int>(kind->GetComponent(c, 0)) : 0;
      const unsigned char grey = k == 1 ? 90 : k == 4 ? 140 : 0;  // sew and internal lines lighter than cut
      rgbs->InsertNextTuple3(grey, grey, grey);
    }
    withColours->GetCellData()->SetScalars(rgbs);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(withColours);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetPosition(0, 0, 0.1);  // above the pieces
    renderer->AddActor(actor);
  }
  if (options.labels && texts && texts->GetNumberOfPoints() > 0) {
    // Piece names always; seam names on request (they crowd a small view).
    auto shownTexts = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    vtkNew<vtkStringArray> names;
    names->SetName("Label");
    auto* label = vtkStringArray::SafeDownCast(texts->GetPointData()->GetAbstractArray("Label"));
    auto* kind = vtkStringArray::SafeDownCast(texts->GetPointData()->GetAbstractArray("LabelKind"));
    for (vtkIdType i = 0; label && i < texts->GetNumberOfPoints(); ++i) {
      const std::string k = kind ? kind->GetValue(i) : "piece";
      if (k != "piece" && !(options.seamLabels && k == "seam")) continue;
      points->InsertNextPoint(texts->GetPoint(i));
      names->InsertNextValue(label->GetValue(i));
    }
    shownTexts->SetPoints(points);
    shownTexts->GetPointData()->AddArray(names);
    vtkNew<vtkLabeledDataMapper> labels;
    labels->SetInputData(shownTexts);
    labels->SetLabelModeToLabelFieldData();
    labels->SetFieldDataName("Label");
    labels->GetLabelTextProperty()->SetColor(0, 0, 0);
    labels->GetLabelTextProperty()->SetFontSize(11);
    labels->GetLabelTextProperty()->SetJustificationToCentered();
    labels->GetLabelTextProperty()->SetVerticalJustificationToCentered();
    labels->GetLabelTextProperty()->ShadowOff();
    vtkNew<vtkActor2D> actor;
    actor->SetMapper(labels);
    renderer->AddActor2D(actor);
  }
  // Flat: look down -z with y up.
  renderer->GetActiveCamera()->SetPosition(0, 0, 1);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  return renderer;
}

}  // namespace plush
