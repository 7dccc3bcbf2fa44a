// Mirrored seams: the seams of the half in front of a toy's mirror plane,
// mirrored onto the other half, so that every seam has its mirror seam and
// the plane is the centre-front and centre-back seam.
#pragma once

#include "mesh/SymmetricSurface.h"
#include "seams/SmoothSeams.h"

#include <optional>
#include <string>
#include <vector>

namespace plush {

struct MirroredSeamMesh {
  SmoothedSeamMesh seams;        // the half's triangles (in their order), then their mirror images
  int halfTriangles = 0;         // triangle t < halfTriangles has its image at t + halfTriangles
  std::vector<int> mirrorVertex; // per vertex: its image (itself on the plane)
  std::vector<int> mirrorEdge;   // per edge: its image (itself on the plane)
};

/// `seams` lie on a refinement of a symmetric surface (their sourceFace and
/// sourceVertex are its, numbered as `symmetry` says) whose two halves meet
/// along seams. The result keeps the half's triangles, edges' kinds and W,
/// and puts their mirror images in place of the other half's. None, with
/// `whyNot` said, when the seams' mesh does not split so (a straightened
/// seam crossed the plane).
std::optional<MirroredSeamMesh> mirrorSeams(const SmoothedSeamMesh& seams, const MirrorSymmetry& symmetry,
                                            std::string* whyNot = nullptr);

/// The edges of `mesh` between its halves (a face of each half beside it):
/// where the centre seams run. Ascending.
std::vector<int> edgesBetweenHalves(const TriMesh& mesh, const MeshTopology& topo, const MirrorSymmetry& symmetry);

}  // namespace plush
