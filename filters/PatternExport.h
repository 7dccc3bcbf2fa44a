// The pattern's VTK views: final seams as lines, the 3D pieces, the flat
// pieces as placed on the fabric.
#pragma once

#include "pattern/MakePattern.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace plush {

/// Lines on `mesh` for every edge with kinds[e] != 0, cell data SeamType
/// (SeamKind bits). Points are the mesh's.
vtkSmartPointer<vtkPolyData> seamLines(vtkPolyData* mesh, const std::vector<std::uint8_t>& kinds);

/// `mesh` (PatternResult::seamMesh) with cell data PieceId (index into pattern.pieces).
vtkSmartPointer<vtkPolyData> piecesOnMesh(const TriMesh& mesh, const std::vector<int>& facePiece);

/// Every piece's triangles in 2D as placed (z = 0, mm), with cell data
/// PieceId and AreaDistortion (A2D / A3D per triangle) and point data SourceVertex.
vtkSmartPointer<vtkPolyData> placedPieces(const Pattern& pattern);

}  // namespace plush
