#include "SeamMeshData.h"

#include "PolyDataConversion.h"
#include "mesh/Errors.h"
#include "seams/SeamGraph.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

namespace plush {
namespace {

void addFieldValue(vtkPolyData* data, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->GetFieldData()->AddArray(a);
}

// The mesh's vertices as the points of a line set.
vtkSmartPointer<vtkPolyData> onMeshPoints(const TriMesh& mesh) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : mesh.positions) points->InsertNextPoint(p.x(), p.y(), p.z());
  out->SetPoints(points);
  return out;
}

double fieldValue(vtkPolyData* data, const char* name) {
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}

}  // namespace

vtkSmartPointer<vtkPolyData> seamMeshPolyData(const SmoothedSeamMesh& seams, vtkPolyData* like) {
  vtkSmartPointer<vtkPolyData> out = toPolyData(seams.mesh);
  if (like)
    for (const char* name : {"NormalizeCenter", "NormalizeScale", "MirrorSymmetry"})
      if (vtkDataArray* a = like->GetFieldData()->GetArray(name)) out->GetFieldData()->AddArray(a);
  return out;
}

vtkSmartPointer<vtkPolyData> seamEdgesPolyData(const SmoothedSeamMesh& seams, const std::vector<std::uint8_t>& kinds) {
  vtkSmartPointer<vtkPolyData> out = onMeshPoints(seams.mesh);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> w;
  w->SetName("W");
  vtkNew<vtkUnsignedCharArray> type;
  type->SetName("SeamType");
  for (int e = 0; e < seams.topo.numEdges(); ++e) {
    const vtkIdType ids[2] = {seams.topo.edges[e][0], seams.topo.edges[e][1]};
    lines->InsertNextCell(2, ids);
    w->InsertNextValue(seams.w[e]);
    type->InsertNextValue(kinds[e]);
  }
  out->SetLines(lines);
  out->GetCellData()->AddArray(w);
  out->GetCellData()->AddArray(type);
  addFieldValue(out, "SeamLengthOnEdges", seams.lengthOnEdges);
  addFieldValue(out, "SeamLengthTaut", seams.lengthTaut);
  addFieldValue(out, "SeamLengthShipped", seams.lengthShipped);
  return out;
}

SmoothedSeamMesh seamMeshFromPolyData(vtkPolyData* mesh, vtkPolyData* edges, const char* stage) {
  SmoothedSeamMesh seams;
  seams.mesh = toTriMesh(mesh);
  seams.topo = buildTopology(seams.mesh);
  vtkDataArray* w = edges ? edges->GetCellData()->GetArray("W") : nullptr;
  vtkDataArray* type = edges ? edges->GetCellData()->GetArray("SeamType") : nullptr;
  if (!w || !type || w->GetNumberOfTuples() != seams.topo.numEdges() || type->GetNumberOfTuples() != seams.topo.numEdges())
    throw SolverFailure(std::string(stage) + ": the edges input does not match the mesh (" +
                        std::to_string(w ? w->GetNumberOfTuples() : 0) + " edges with W for " +
                        std::to_string(seams.topo.numEdges()) + " mesh edges)");
  seams.w.resize(seams.topo.numEdges());
  seams.kinds.resize(seams.topo.numEdges());
  for (int e = 0; e < seams.topo.numEdges(); ++e) {
    seams.w[e] = w->GetTuple1(e);
    seams.kinds[e] = static_cast<std::uint8_t>(type->GetTuple1(e));
  }
  seams.lengthOnEdges = fieldValue(edges, "SeamLengthOnEdges");
  seams.lengthTaut = fieldValue(edges, "SeamLengthTaut");
  seams.lengthShipped = fieldValue(edges, "SeamLengthShipped");
  return seams;
}

vtkSmartPointer<vtkPolyData> seamSegmentLines(const SmoothedSeamMesh& seams, const std::vector<std::uint8_t>& kinds,
                                              const std::vector<int>& nodes, const std::vector<int>* facePiece) {
  vtkSmartPointer<vtkPolyData> out = onMeshPoints(seams.mesh);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> type, segmentId;
  type->SetName("SeamType");
  segmentId->SetName("SegmentId");
  vtkNew<vtkDoubleArray> cost;
  cost->SetName("SegmentCost");
  const std::vector<SeamSegment> segments = seamSegments(seams.mesh, seams.topo, kinds, seams.w, nodes);
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (int e : segments[s].edges) {
      const vtkIdType ids[2] = {seams.topo.edges[e][0], seams.topo.edges[e][1]};
      lines->InsertNextCell(2, ids);
      type->InsertNextValue(kinds[e]);
      segmentId->InsertNextValue(static_cast<int>(s));
      cost->InsertNextValue(segments[s].cost);
    }
  out->SetLines(lines);
  if (facePiece) {
    // A seam with one piece on both sides is a dart (or a slit).
    vtkNew<vtkUnsignedCharArray> dart;
    dart->SetName("Dart");
    for (const SeamSegment& segment : segments)
      for (int e : segment.edges) {
        const auto& faces = seams.topo.edgeFaces[e];
        dart->InsertNextValue(faces.size() == 2 && (*facePiece)[faces[0]] == (*facePiece)[faces[1]] ? 1 : 0);
      }
    out->GetCellData()->AddArray(dart);
  }
  out->GetCellData()->AddArray(type);
  out->GetCellData()->AddArray(segmentId);
  out->GetCellData()->AddArray(cost);
  return out;
}

std::vector<int> extremePointVertices(vtkPolyData* extremePoints) {
  std::vector<int> vertices;
  vtkDataArray* a = extremePoints ? extremePoints->GetPointData()->GetArray("MeshVertex") : nullptr;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i) vertices.push_back(static_cast<int>(a->GetTuple1(i)));
  return vertices;
}

void attachMirrorSymmetry(vtkPolyData* data, const MirrorSymmetry& symmetry) {
  vtkNew<vtkDoubleArray> a;
  a->SetName("MirrorSymmetry");
  const MirrorPlane& p = symmetry.plane;
  for (double v : {p.point.x(), p.point.y(), p.point.z(), p.normal.x(), p.normal.y(), p.normal.z(), p.meanError,
                   static_cast<double>(symmetry.halfVertices), static_cast<double>(symmetry.planeVertices),
                   static_cast<double>(symmetry.halfFaces)})
    a->InsertNextValue(v);
  data->GetFieldData()->AddArray(a);
}

std::optional<MirrorSymmetry> mirrorSymmetryOf(vtkPolyData* data) {
  vtkDataArray* a = data ? data->GetFieldData()->GetArray("MirrorSymmetry") : nullptr;
  if (!a || a->GetNumberOfTuples() * a->GetNumberOfComponents() != 10) return std::nullopt;
  auto at = [&](int i) { return a->GetComponent(i, 0); };
  MirrorSymmetry s;
  s.plane.point = {at(0), at(1), at(2)};
  s.plane.normal = {at(3), at(4), at(5)};
  s.plane.meanError = at(6);
  s.halfVertices = static_cast<int>(at(7));
  s.planeVertices = static_cast<int>(at(8));
  s.halfFaces = static_cast<int>(at(9));
  return s;
}

}  // namespace plush
