#include "PolyDataConversion.h"

#include "mesh/Errors.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace plush {

TriMesh toTriMesh(vtkPolyData* pd) {
  TriMesh mesh;
  if (!pd) return mesh;
  const vtkIdType np = pd->GetNumberOfPoints();
  mesh.positions.resize(np);
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    pd->GetPoint(i, p);
    mesh.positions[i] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  vtkDataArray* sourceFace = pd->GetCellData()->GetArray("SourceFace");
  vtkDataArray* faceLabel = pd->GetCellData()->GetArray("FaceLabel");
  vtkDataArray* sourceVertex = pd->GetPointData()->GetArray("SourceVertex");
  // Polygons come after verts and lines in vtkPolyData's cell numbering.
  const vtkIdType polyOffset = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  vtkCellArray* polys = pd->GetPolys();
  const auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType cell = 0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cell) {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    const vtkIdType cellId = polyOffset + cell;
    for (vtkIdType k = 1; k + 1 < n; ++k) {
      mesh.triangles.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[k]), static_cast<int>(ids[k + 1])});
      mesh.sourceFace.push_back(sourceFace ? static_cast<int>(sourceFace->GetTuple1(cellId))
                                           : static_cast<int>(cell));
      mesh.faceLabel.push_back(faceLabel ? static_cast<int>(faceLabel->GetTuple1(cellId)) : 0);
    }
  }
  if (sourceVertex) {
    mesh.sourceVertex.resize(np);
    for (vtkIdType i = 0; i < np; ++i) mesh.sourceVertex[i] = static_cast<int>(sourceVertex->GetTuple1(i));
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v)
    points->SetPoint(v, mesh.positions[v].x(), mesh.positions[v].y(), mesh.positions[v].z());
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.numTriangles(), 3 * mesh.numTriangles());
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  auto intCellArray = [&](const char* name, const std::vector<int>& values) {
    if (values.size() != mesh.triangles.size()) return;
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
    pd->GetCellData()->AddArray(a);
  };
  intCellArray("SourceFace", mesh.sourceFace);
  intCellArray("FaceLabel", mesh.faceLabel);
  if (mesh.sourceVertex.size() == mesh.positions.size()) {
    vtkNew<vtkIntArray> a;
    a->SetName("SourceVertex");
    a->SetNumberOfValues(mesh.numVertices());
    for (int v = 0; v < mesh.numVertices(); ++v) a->SetValue(v, mesh.sourceVertex[v]);
    pd->GetPointData()->AddArray(a);
  }
  return pd;
}

void addPointArray(vtkPolyData* pd, const std::string& name, const double* values, int components) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(pd->GetNumberOfPoints());
  std::copy(values, values + components * pd->GetNumberOfPoints(), a->GetPointer(0));
  pd->GetPointData()->AddArray(a);
}

vtkDataArray* requirePointArray(vtkPolyData* pd, const std::string& name, const std::string& stage) {
  vtkDataArray* a = pd->GetPointData()->GetArray(name.c_str());
  if (!a || a->GetNumberOfTuples() != pd->GetNumberOfPoints())
    throw SolverFailure(stage + ": the input has no point array " + name +
                        " (connect the stage that computes it upstream)");
  return a;
}

}  // namespace plush
