#include "PatternExport.h"

#include "PolyDataConversion.h"

#include <Eigen/Geometry>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

namespace plush {

vtkSmartPointer<vtkPolyData> piecesOnMesh(const TriMesh& mesh, const std::vector<int>& facePiece) {
  vtkSmartPointer<vtkPolyData> out = toPolyData(mesh);
  vtkNew<vtkIntArray> piece;
  piece->SetName("PieceId");
  piece->SetNumberOfValues(mesh.numTriangles());
  for (int f = 0; f < mesh.numTriangles(); ++f)
    piece->SetValue(f, f < static_cast<int>(facePiece.size()) ? facePiece[f] : -1);
  out->GetCellData()->AddArray(piece);
  return out;
}

vtkSmartPointer<vtkPolyData> placedPieces(const Pattern& pattern) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkIntArray> pieceId, sourceVertex;
  pieceId->SetName("PieceId");
  sourceVertex->SetName("SourceVertex");
  vtkNew<vtkDoubleArray> distortion;
  distortion->SetName("AreaDistortion");
  for (std::size_t p = 0; p < pattern.pieces.size(); ++p) {
    const PatternPiece& piece = pattern.pieces[p];
    const double a = piece.placement.rotationDeg * M_PI / 180.0;
    const vtkIdType base = points->GetNumberOfPoints();
    for (std::size_t v = 0; v < piece.vertices2d.size(); ++v) {
      const Eigen::Vector2d& q = piece.vertices2d[v];
      points->InsertNextPoint(std::cos(a) * q.x() - std::sin(a) * q.y() + piece.placement.x,
                              std::sin(a) * q.x() + std::cos(a) * q.y() + piece.placement.y, 0.0);
      sourceVertex->InsertNextValue(piece.vertexSource[v]);
    }
    for (const auto& t : piece.triangles) {
      const vtkIdType ids[3] = {base + t[0], base + t[1], base + t[2]};
      tris->InsertNextCell(3, ids);
      pieceId->InsertNextValue(static_cast<int>(p));
      const Eigen::Vector2d e1 = piece.vertices2d[t[1]] - piece.vertices2d[t[0]];
      const Eigen::Vector2d e2 = piece.vertices2d[t[2]] - piece.vertices2d[t[0]];
      const double a2 = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
      const double a3 = 0.5 * (piece.vertices3d[t[1]] - piece.vertices3d[t[0]])
                                  .cross(piece.vertices3d[t[2]] - piece.vertices3d[t[0]])
                                  .norm();
      distortion->InsertNextValue(a3 > 0 ? a2 / a3 : 0.0);
    }
  }
  out->SetPoints(points);
  out->SetPolys(tris);
  out->GetCellData()->AddArray(pieceId);
  out->GetCellData()->AddArray(distortion);
  out->GetPointData()->AddArray(sourceVertex);
  return out;
}

vtkSmartPointer<vtkPolyData> drawingLines(const PatternDrawing& drawing) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> kind, piece;
  kind->SetName("LineKind");
  piece->SetName("PieceId");
  for (std::size_t p = 0; p < drawing.pieces.size(); ++p)
    for (const auto& path : drawing.pieces[p].paths) {
      if (path.points.size() < 2) continue;  // nothing to draw (a VTK line needs two points)
      std::vector<vtkIdType> ids;
      for (const auto& q : path.points) ids.push_back(points->InsertNextPoint(q.x(), q.y(), 0.0));
      if (path.closed && !ids.empty()) ids.push_back(ids.front());
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      kind->InsertNextValue(static_cast<int>(path.layer));
      piece->InsertNextValue(static_cast<int>(p));
    }
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetCellData()->AddArray(kind);
  out->GetCellData()->AddArray(piece);
  return out;
}

}  // namespace plush
