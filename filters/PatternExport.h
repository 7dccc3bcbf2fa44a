// The pattern's VTK views: the 3D pieces and the flat pieces as placed on
// the fabric (seam lines: SeamMeshData.h).
#pragma once

#include "pattern/MakePattern.h"
#include "pattern/PatternDrawing.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace plush {

/// `mesh` (PatternResult::seamMesh) with cell data PieceId (index into pattern.pieces).
vtkSmartPointer<vtkPolyData> piecesOnMesh(const TriMesh& mesh, const std::vector<int>& facePiece);

/// Every piece's triangles in 2D as placed (z = 0, mm), with cell data
/// PieceId and AreaDistortion (A2D / A3D per triangle) and point data SourceVertex.
vtkSmartPointer<vtkPolyData> placedPieces(const Pattern& pattern);

/// The drawing's lines (pattern_lines.vtp): cell data LineKind (the path's
/// layer) and PieceId.
vtkSmartPointer<vtkPolyData> drawingLines(const PatternDrawing& drawing);

}  // namespace plush
