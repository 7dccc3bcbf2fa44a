#include "FieldView.h"

#include "SeamsView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkDoubleArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace plush {
namespace {

using AxisVector = std::array<double, 3>;

// Robust colour range: a few spikes (curvature at a needle vertex) must not
// flatten the whole map.
void percentileRange(vtkDataArray* a, bool clamp, double range[2]) {
  a->GetRange(range, 0);
  if (!clamp || a->GetNumberOfTuples() < 50) return;
  std::vector<double> v(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) v[i] = a->GetComponent(i, 0);
  std::sort(v.begin(), v.end());
  range[0] = v[v.size() * 2 / 100];
  range[1] = v[v.size() * 98 / 100];
  if (range[1] <= range[0]) a->GetRange(range, 0);
}

AxisVector parseAxis(const std::string& text) {
  AxisVector v{0, 0, 0};
  const bool negative = !text.empty() && text[0] == '-';
  const std::string name = negative ? text.substr(1) : text;
  if (name != "x" && name != "y" && name != "z") throw std::invalid_argument("not an axis: " + text);
  v[name[0] - 'x'] = negative ? -1.0 : 1.0;
  return v;
}

// The mesh with the bone field `array` made from BoneIds and BoneWeights:
// RGB colours (all bones) or the weight of `bone`; null without them.
vtkSmartPointer<vtkPolyData> withBoneField(vtkPolyData* mesh, const std::string& array, int bone) {
  vtkDataArray* ids = mesh->GetPointData()->GetArray("BoneIds");
  vtkDataArray* weights = mesh->GetPointData()->GetArray("BoneWeights");
  if (!ids || !weights || ids->GetNumberOfComponents() != weights->GetNumberOfComponents()) return nullptr;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  const int k = ids->GetNumberOfComponents();
  if (array == kAllBonesField) {
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName(kAllBonesField);
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(n);
    for (vtkIdType v = 0; v < n; ++v) {
      double mixed[3] = {0, 0, 0}, total = 0;
      for (int c = 0; c < k; ++c) {
        const double w = weights->GetComponent(v, c);
        const int id = static_cast<int>(ids->GetComponent(v, c));
        if (id < 0 || w <= 0) continue;
        double colour[3];
        pieceColour(id, colour);
        for (int j = 0; j < 3; ++j) mixed[j] += w * colour[j];
        total += w;
      }
      for (int j = 0; j < 3; ++j) rgb->SetComponent(v, j, 255.0 * (total > 0 ? mixed[j] / total : 0.8));
    }
    out->GetPointData()->AddArray(rgb);
  } else {
    vtkNew<vtkDoubleArray> weight;
    weight->SetName(kBoneWeightField);
    weight->SetNumberOfTuples(n);
    for (vtkIdType v = 0; v < n; ++v) {
      double w = 0;
      for (int c = 0; c < k; ++c)
        if (static_cast<int>(ids->GetComponent(v, c)) == bone) w += weights->GetComponent(v, c);
      weight->SetValue(v, w);
    }
    out->GetPointData()->AddArray(weight);
  }
  return out;
}

}  // namespace

int strongestBone(vtkPolyData* mesh, long long v) {
  vtkDataArray* ids = mesh ? mesh->GetPointData()->GetArray("BoneIds") : nullptr;
  vtkDataArray* weights = mesh ? mesh->GetPointData()->GetArray("BoneWeights") : nullptr;
  if (!ids || !weights || v < 0 || v >= ids->GetNumberOfTuples()) return -1;
  int best = -1;
  double bestWeight = 0;
  for (int c = 0; c < ids->GetNumberOfComponents(); ++c)
    if (weights->GetComponent(v, c) > bestWeight) bestWeight = weights->GetComponent(v, c), best = static_cast<int>(ids->GetComponent(v, c));
  return best;
}

vtkSmartPointer<vtkScalarBarActor> makeScalarBar(vtkScalarsToColors* colours, const std::string& title) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(colours);
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  bar->UnconstrainedFontSizeOn();
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->SetFontSize(11);
  bar->SetWidth(0.08);
  bar->SetHeight(0.5);
  return bar;
}

CameraAxes sideView(const std::string& upAxis, const std::string& side) {
  std::string up = upAxis;
  if (!up.empty() && up[0] == '+') up.erase(0, 1);
  if (up.empty()) up = "y";
  const bool zUp = up.back() == 'z';
  const std::string front = zUp ? "y" : "-z", back = zUp ? "-y" : "z";
  const std::string left = up.back() == 'x' ? "y" : "x", right = "-" + left;  // the axis neither up nor front
  return {side == "front" ? front : side == "back" ? back : side == "left" ? left : right, up};
}

void setCameraAxes(vtkRenderer* renderer, const CameraAxes& axes) {
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  AxisVector look{0, 0, 0}, up{0, 0, 0};
  if (axes.look.empty() || axes.up.empty()) {
    // Thinnest extent as the view direction, middle extent up.
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) {
      return bounds[2 * a + 1] - bounds[2 * a] < bounds[2 * b + 1] - bounds[2 * b];
    });
    look[order[0]] = 1.0;
    up[order[1]] = 1.0;
  }
  if (!axes.look.empty()) look = parseAxis(axes.look);
  if (!axes.up.empty()) up = parseAxis(axes.up);
  if (std::abs(look[0] * up[0] + look[1] * up[1] + look[2] * up[2]) > 0.5)
    throw std::invalid_argument("the up axis must differ from the look axis");
  const double c[3] = {0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])};
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] - look[0], c[1] - look[1], c[2] - look[2]);
  camera->SetViewUp(up.data());
  renderer->ResetCamera();
}

vtkSmartPointer<vtkRenderer> makeFieldView(vtkPolyData* mesh, vtkPolyData* extremePoints,
                                           vtkPolyData* skeleton, const FieldViewOptions& options) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkPolyDataMapper> meshMapper;
  const bool allBones = options.array == kAllBonesField, oneBone = options.array == kBoneWeightField;
  vtkSmartPointer<vtkPolyData> bones = allBones || oneBone ? withBoneField(mesh, options.array, options.bone) : nullptr;
  if (bones) mesh = bones;
  meshMapper->SetInputData(mesh);
  vtkDataArray* field = options.array.empty() ? nullptr : mesh->GetPointData()->GetArray(options.array.c_str());
  const bool onCells = !field && !options.array.empty() && mesh->GetCellData()->GetArray(options.array.c_str());
  if (onCells) field = mesh->GetCellData()->GetArray(options.array.c_str());
  if (field && allBones) {
    meshMapper->SetScalarModeToUsePointFieldData();
    meshMapper->SelectColorArray(kAllBonesField);
    meshMapper->SetColorModeToDirectScalars();
    meshMapper->ScalarVisibilityOn();
  } else if (field) {
    double range[2];
    percentileRange(field, options.clampOutliers && !oneBone, range);
    if (oneBone) range[0] = 0, range[1] = 1;
    vtkNew<vtkLookupTable> lut;  // blue (low: good seam places) to red (high)
    lut->SetHueRange(0.667, 0.0);
    lut->SetNumberOfTableValues(256);
    lut->SetRange(range);
    lut->Build();
    meshMapper->SetLookupTable(lut);
    if (onCells) meshMapper->SetScalarModeToUseCellFieldData();
    else meshMapper->SetScalarModeToUsePointFieldData();
    meshMapper->SelectColorArray(options.array.c_str());
    meshMapper->SetScalarRange(range);
    meshMapper->ScalarVisibilityOn();
    const std::string title = !options.title.empty() ? options.title
                              : oneBone             ? "bone " + std::to_string(options.bone)
                                                    : options.array;
    auto bar = makeScalarBar(lut, title);
    renderer->AddActor2D(bar);
  } else {
    meshMapper->ScalarVisibilityOff();
  }
  vtkNew<vtkActor> meshActor;
  meshActor->SetMapper(meshMapper);
  if (!field) meshActor->GetProperty()->SetColor(0.85, 0.75, 0.6);
  meshActor->GetProperty()->SetOpacity(options.meshOpacity);
  if (mesh->GetNumberOfLines() > 0) meshActor->GetProperty()->SetLineWidth(2.0);
  renderer->AddActor(meshActor);
  if (options.underlay) {
    // Pushed back a little so the edges on it stay in front.
    vtkNew<vtkPolyDataMapper> surfaceMapper;
    surfaceMapper->SetInputData(options.underlay);
    surfaceMapper->ScalarVisibilityOff();
    surfaceMapper->SetResolveCoincidentTopologyToPolygonOffset();
    vtkNew<vtkActor> surface;
    surface->SetMapper(surfaceMapper);
    surface->GetProperty()->SetColor(0.92, 0.92, 0.92);
    surface->GetProperty()->SetOpacity(options.meshOpacity);
    surface->PickableOff();
    renderer->AddActor(surface);
  }

  double bounds[6];
  mesh->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  if (extremePoints && extremePoints->GetNumberOfPoints() > 0) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.012 * diagonal);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(extremePoints);
    glyphs->SetSourceConnection(sphere->GetOutputPort());
    glyphs->ScalingOff();
    glyphs->SetColorModeToColorByScalar();
    glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "ExtremeKind");
    vtkNew<vtkLookupTable> kindColours;
    kindColours->SetNumberOfTableValues(2);
    kindColours->SetTableValue(0, 0.1, 0.3, 1.0);  // -1: protrusion tip
    kindColours->SetTableValue(1, 0.9, 0.1, 0.1);  // +1: maximum
    kindColours->SetRange(-1, 1);
    kindColours->Build();
    vtkNew<vtkPolyDataMapper> glyphMapper;
    glyphMapper->SetInputConnection(glyphs->GetOutputPort());
    glyphMapper->SetLookupTable(kindColours);
    glyphMapper->SetScalarRange(-1, 1);
    glyphMapper->SetScalarModeToUsePointFieldData();
    glyphMapper->SelectColorArray("ExtremeKind");
    vtkNew<vtkActor> glyphActor;
    glyphActor->SetMapper(glyphMapper);
    renderer->AddActor(glyphActor);
  }
  if (skeleton && skeleton->GetNumberOfPoints() > 0) {
    // Each bone in its colour (the colours of the all-bones field); with one
    // bone's weight shown, that bone thick and dark, the others thin and grey.
    vtkDataArray* boneIds = skeleton->GetCellData()->GetArray("BoneId");
    auto coloured = vtkSmartPointer<vtkPolyData>::New();
    coloured->ShallowCopy(skeleton);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("BoneColour");
    rgb->SetNumberOfComponents(3);
    for (vtkIdType c = 0; c < skeleton->GetNumberOfCells(); ++c) {
      const int id = boneIds ? static_cast<int>(boneIds->GetTuple1(c)) : 0;
      double colour[3] = {0.1, 0.1, 0.1};
      if (oneBone) {
        if (id != options.bone) colour[0] = colour[1] = colour[2] = 0.6;
      } else if (boneIds) {
        pieceColour(id, colour);
        for (double& v : colour) v *= 0.7;  // darker than the mesh under it
      }
      rgb->InsertNextTuple3(255 * colour[0], 255 * colour[1], 255 * colour[2]);
    }
    coloured->GetCellData()->SetScalars(rgb);
    vtkNew<vtkPolyDataMapper> boneMapper;
    boneMapper->SetInputData(coloured);
    boneMapper->SetScalarModeToUseCellData();
    boneMapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> boneActor;
    boneActor->SetMapper(boneMapper);
    boneActor->GetProperty()->SetLineWidth(oneBone ? 2.0 : 3.0);
    boneActor->PickableOff();
    renderer->AddActor(boneActor);
    if (oneBone && boneIds) {
      // The chosen bone once more, thick, on top.
      auto chosen = vtkSmartPointer<vtkPolyData>::New();
      chosen->SetPoints(skeleton->GetPoints());
      vtkNew<vtkCellArray> lines;
      for (vtkIdType c = 0; c < skeleton->GetNumberOfCells(); ++c)
        if (static_cast<int>(boneIds->GetTuple1(c)) == options.bone) lines->InsertNextCell(skeleton->GetCell(c));
      chosen->SetLines(lines);
      vtkNew<vtkPolyDataMapper> chosenMapper;
      chosenMapper->SetInputData(chosen);
      chosenMapper->ScalarVisibilityOff();
      vtkNew<vtkActor> chosenActor;
      chosenActor->SetMapper(chosenMapper);
      chosenActor->GetProperty()->SetColor(0.05, 0.05, 0.05);
      chosenActor->GetProperty()->SetLineWidth(6.0);
      chosenActor->PickableOff();
      renderer->AddActor(chosenActor);
    }
  }

  setCameraAxes(renderer, {});
  return renderer;
}

}  // namespace plush
