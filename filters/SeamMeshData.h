// How the seam stages hand a mesh with seams to the next stage: the mesh as
// polydata (port "mesh") and one line per topology edge with cell data W and
// SeamType (port "edges"; SeamKind bits, 0 for no seam), plus the seam
// lengths before and after smoothing as field data of the edges.
#pragma once

#include "mesh/SymmetricSurface.h"
#include "seams/SmoothSeams.h"

#include <vtkSmartPointer.h>

#include <optional>

class vtkPolyData;

namespace plush {

/// The mesh, with `like`'s field data (NormalizeCenter, NormalizeScale,
/// MirrorSymmetry) when given.
vtkSmartPointer<vtkPolyData> seamMeshPolyData(const SmoothedSeamMesh& seams, vtkPolyData* like = nullptr);

/// One line per edge of seams.topo, cell data W and SeamType (`kinds`, per edge).
vtkSmartPointer<vtkPolyData> seamEdgesPolyData(const SmoothedSeamMesh& seams, const std::vector<std::uint8_t>& kinds);

/// Back from the two: the mesh, its topology, kinds and W. Throws
/// SolverFailure naming `stage` when the edges do not match the mesh.
SmoothedSeamMesh seamMeshFromPolyData(vtkPolyData* mesh, vtkPolyData* edges, const char* stage);

/// The seams as lines on `seams.mesh`, one cell per seam edge, with cell
/// data SeamType, SegmentId (the chain between nodes it is on) and
/// SegmentCost (that chain's length-weighted mean W); with `facePiece` (per
/// triangle) also Dart (1: the same piece on both sides).
vtkSmartPointer<vtkPolyData> seamSegmentLines(const SmoothedSeamMesh& seams, const std::vector<std::uint8_t>& kinds,
                                              const std::vector<int>& nodes, const std::vector<int>* facePiece = nullptr);

/// Field data MirrorSymmetry (10 doubles: the plane's point and normal, its
/// residual, the half's vertices, the plane's vertices, the half's faces):
/// how a symmetric mesh numbers its mirror images.
void attachMirrorSymmetry(vtkPolyData* data, const MirrorSymmetry& symmetry);
std::optional<MirrorSymmetry> mirrorSymmetryOf(vtkPolyData* data);

/// The extreme points' mesh vertices (point data MeshVertex), or empty.
std::vector<int> extremePointVertices(vtkPolyData* extremePoints);

}  // namespace plush
