#include "SeamsView.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace plush {

void pieceColour(int id, double rgb[3]) {
  // Twelve soft, distinct colours; pieces further on repeat them.
  static const double table[12][3] = {{0.55, 0.71, 0.86}, {0.99, 0.75, 0.44}, {0.60, 0.84, 0.58}, {0.98, 0.60, 0.60},
                                      {0.78, 0.69, 0.84}, {0.80, 0.66, 0.56}, {0.97, 0.71, 0.85}, {0.75, 0.75, 0.75},
                                      {0.86, 0.86, 0.55}, {0.55, 0.84, 0.85}, {0.70, 0.80, 0.95}, {0.95, 0.85, 0.65}};
  const int k = ((id % 12) + 12) % 12;
  for (int c = 0; c < 3; ++c) rgb[c] = table[k][c];
}

void seamKindColour(int seamType, double rgb[3], bool dart) {
  const double* c;
  static const double texture[3] = {0.95, 0.55, 0.10}, segmentation[3] = {0.10, 0.60, 0.20},
                      cut[3] = {0.85, 0.15, 0.15}, structural[3] = {0.10, 0.30, 0.85},
                      locked[3] = {0.70, 0.10, 0.75}, darts[3] = {0.0, 0.65, 0.70},
                      designed[3] = {0.85, 0.45, 0.65};
  if (seamType & 16) c = locked;
  else if (seamType & 4) c = texture;
  else if (dart) c = darts;
  else if (seamType & 2) c = segmentation;
  else if (seamType & 32) c = designed;  // mapped from a template
  else if (seamType & 8) c = cut;
  else c = structural;
  for (int k = 0; k < 3; ++k) rgb[k] = c[k];
}

vtkSmartPointer<vtkRenderer> makeSeamsView(vtkPolyData* pieces, vtkPolyData* seams, vtkPolyData* candidates,
                                           const SeamsViewOptions& options) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1, 1, 1);
  if (!pieces || pieces->GetNumberOfPoints() == 0) return renderer;
  double bounds[6];
  pieces->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  // Pieces: one colour each, as a colour per cell.
  auto coloured = vtkSmartPointer<vtkPolyData>::New();
  coloured->ShallowCopy(pieces);
  vtkDataArray* piece = pieces->GetCellData()->GetArray("PieceId");
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("PieceColour");
  colours->SetNumberOfComponents(3);
  for (vtkIdType c = 0; c < pieces->GetNumberOfCells(); ++c) {
    double rgb[3] = {0.8, 0.8, 0.8};
    const int id = piece ? static_cast<int>(piece->GetComponent(c, 0)) : -1;
    if (piece) pieceColour(id, rgb);
    const bool part = options.highlightSurface && options.highlightSurface->GetNumberOfCells() > 0;
    const double fade = !part && (options.highlightPiece < 0 || options.highlightPiece == id) ? 0.0 : 0.6;
    for (double& v : rgb) v += fade * (1 - v);
    colours->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
  }
  coloured->GetCellData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputData(coloured);
  meshMapper->SetScalarModeToUseCellData();
  meshMapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> mesh;
  mesh->SetMapper(meshMapper);
  renderer->AddActor(mesh);

  auto addLines = [&](vtkPolyData* lines, double radius, double opacity, bool byKind) {
    if (!lines || lines->GetNumberOfCells() == 0) return;
    auto withColours = vtkSmartPointer<vtkPolyData>::New();
    withColours->ShallowCopy(lines);
    vtkDataArray* kind = lines->GetCellData()->GetArray("SeamType");
    vtkDataArray* dart = lines->GetCellData()->GetArray("Dart");
    vtkNew<vtkUnsignedCharArray> rgbs;
    rgbs->SetName("SeamColour");
    rgbs->SetNumberOfComponents(3);
    for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
      double rgb[3] = {0.45, 0.45, 0.45};
      if (byKind && kind) seamKindColour(static_cast<int>(kind->GetComponent(c, 0)), rgb, dart && dart->GetComponent(c, 0) > 0);
      rgbs->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
    }
    withColours->GetCellData()->SetScalars(rgbs);
    vtkNew<vtkTubeFilter> tubes;
    tubes->SetInputData(withColours);
    tubes->SetRadius(radius);
    tubes->SetNumberOfSides(8);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(tubes->GetOutputPort());
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetOpacity(opacity);
    renderer->AddActor(actor);
  };
  if (options.highlightSurface && options.highlightSurface->GetNumberOfCells() > 0) {
    // Drawn over the (faded) pieces, coincident, pulled to the front.
    vtkNew<vtkPolyDataMapper> partMapper;
    partMapper->SetInputData(options.highlightSurface);
    partMapper->ScalarVisibilityOff();
    partMapper->SetResolveCoincidentTopologyToPolygonOffset();
    partMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1, -1);
    vtkNew<vtkActor> part;
    part->SetMapper(partMapper);
    part->GetProperty()->SetColor(1.0, 0.85, 0.0);
    renderer->AddActor(part);
  }
  const double radius = options.tubeRadius > 0 ? options.tubeRadius : 0.003 * diagonal;
  if (options.showCandidates) addLines(candidates, 0.4 * radius, 0.5, false);
  addLines(seams, radius, 1.0, true);
  renderer->ResetCamera();
  return renderer;
}

}  // namespace plush
