#include "mesh/Prepare.h"

#include "mesh/Errors.h"
#include "mesh/MeshOrient.h"
#include "mesh/MeshTopology.h"
#include "parts/MeshUnion.h"

#include <algorithm>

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

// Refused only for having several components (each closed and sound).
bool onlySeveralComponents(const MeshCheckReport& report) {
  bool several = false;
  for (const MeshProblem& p : report.problems) {
    if (p.severity != Severity::Fatal) continue;
    if (p.kind != "several-components") return false;
    several = true;
  }
  return several;
}

// The components of `mesh` as meshes of their own, each oriented outward.
std::vector<TriMesh> splitComponents(const TriMesh& mesh, const std::string& sourceName) {
  const MeshTopology topo = buildTopology(mesh);
  std::vector<int> component;
  const int count = faceComponents(topo, mesh.numTriangles(), component);
  std::vector<TriMesh> parts(count);
  // A vertex is in one component only (the check refused shared vertices).
  std::vector<int> index(mesh.numVertices(), -1);
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    TriMesh& part = parts[component[f]];
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      int& v = index[mesh.triangles[f][k]];
      if (v < 0) v = part.numVertices(), part.positions.push_back(mesh.positions[mesh.triangles[f][k]]);
      t[k] = v;
    }
    part.triangles.push_back(t);
  }
  for (TriMesh& part : parts) {
    ensureFaceArrays(part);
    orientOutward(part, sourceName);
  }
  return parts;
}

}  // namespace

PreparedMesh prepareMesh(const TriMesh& input, const std::string& sourceName,
                         const PrepareOptions& options) {
  PreparedMesh out;
  CheckOptions check;
  check.fillHoles = options.fillHoles;
  check.checkSelfIntersections = options.checkSelfIntersections;
  out.report = checkMesh(input, sourceName, check);
  TriMesh mesh = input;
  if (options.unionComponents && onlySeveralComponents(out.report)) {
    // Each component closed (the check found nothing else fatal): their
    // union is the model, and the pattern refers to it.
    const std::vector<TriMesh> parts = splitComponents(input, sourceName);
    LabelledUnion united;
    try {
      united = labelledUnion(parts, meanEdgeLength(input));
    } catch (const SolverFailure& e) {
      throw InvalidInput(sourceName + ": its " + std::to_string(parts.size()) +
                         " components could not be unioned into one surface (" + e.what() + ")");
    }
    mesh = std::move(united.mesh);
    mesh.faceLabel = std::move(united.faceComponent);
    mesh.sourceFace.clear();
    mesh.sourceVertex.clear();
    ensureFaceArrays(mesh);
    out.unitedComponents = static_cast<int>(parts.size());
    out.unionMesh = mesh;
    const MeshCheckReport after = checkMesh(mesh, sourceName + " (union of its components)", check);
    if (after.hasFatal()) throw InvalidInput(after.refusal());
  } else if (out.report.hasFatal()) {
    throw InvalidInput(out.report.refusal());
  }

  out.mesh = mesh;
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
