#include "mesh/Prepare.h"

#include "mesh/Errors.h"
#include "mesh/MeshOrient.h"

namespace plush {
namespace {

// Drops vertices no triangle uses, keeping sourceVertex pointing at the input.
int dropUnreferencedVertices(TriMesh& mesh) {
  std::vector<int> newIndex(mesh.numVertices(), -1);
  for (const auto& t : mesh.triangles)
    for (int v : t) newIndex[v] = 0;
  int kept = 0;
  for (int& n : newIndex)
    if (n == 0) n = kept++;
  const int dropped = mesh.numVertices() - kept;
  if (dropped == 0) return 0;
  std::vector<Eigen::Vector3d> positions(kept);
  std::vector<int> source(kept);
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (newIndex[v] >= 0) {
      positions[newIndex[v]] = mesh.positions[v];
      source[newIndex[v]] = mesh.sourceVertex[v];
    }
  for (auto& t : mesh.triangles)
    for (int& v : t) v = newIndex[v];
  mesh.positions = std::move(positions);
  mesh.sourceVertex = std::move(source);
  return dropped;
}

}  // namespace

PreparedMesh prepareMesh(const TriMesh& input, const std::string& sourceName,
                         const PrepareOptions& options) {
  PreparedMesh out;
  CheckOptions check;
  check.fillHoles = options.fillHoles;
  check.checkSelfIntersections = options.checkSelfIntersections;
  out.report = checkMesh(input, sourceName, check);
  if (out.report.hasFatal()) throw InvalidInput(out.report.refusal());

  out.mesh = input;
  ensureFaceArrays(out.mesh);
  if (out.mesh.sourceVertex.size() != out.mesh.positions.size()) {
    out.mesh.sourceVertex.resize(out.mesh.positions.size());
    for (int v = 0; v < out.mesh.numVertices(); ++v) out.mesh.sourceVertex[v] = v;
  }
  out.droppedVertices = dropUnreferencedVertices(out.mesh);
  out.flippedTriangles = orientOutward(out.mesh, sourceName);
  if (out.report.boundaryEdges > 0 && options.fillHoles) {
    out.holes = fillHoles(out.mesh);
    // Filling must leave a closed surface, or the later stages would see an open one.
    const MeshCheckReport after = checkMesh(out.mesh, sourceName, {false, false});
    if (after.hasFatal())
      throw InvalidInput(sourceName + ": hole filling did not give a closed manifold surface: " +
                         after.refusal());
    out.flippedTriangles += orientOutward(out.mesh, sourceName);
  }
  out.transform = normalizeToUnitDiagonal(out.mesh);
  return out;
}

}  // namespace plush
