#include "mesh/Prepare.h"

#include "mesh/Errors.h"
#include "mesh/MeshOrient.h"
#include "mesh/MeshTopology.h"
#include "parts/MeshUnion.h"

#include <algorithm>
#include <map>
#include <utility>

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

// The closed surface as `base` (the mesh the sources refer to) plus the
// patches: base's vertices and faces in their order (a polygon from the
// outline of its fan of triangles, as oriented now), then the patches'
// vertices and triangles, which get the ids that follow as their sources.
void describeFilledSurface(const TriMesh& base, PreparedMesh& out) {
  TriMesh& mesh = out.mesh;
  out.filledPositions = base.positions;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (mesh.sourceVertex[v] < 0) {
      mesh.sourceVertex[v] = static_cast<int>(out.filledPositions.size());
      out.filledPositions.push_back(mesh.positions[v]);
    }
  int baseFaces = 0;
  for (int s : mesh.sourceFace) baseFaces = std::max(baseFaces, s + 1);
  // Each base face's outline: its triangles' edges not shared inside it.
  std::vector<std::vector<std::pair<int, int>>> edges(baseFaces);
  std::vector<int> first(baseFaces, -1);  // the fan's corner: the first vertex of its first triangle
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (mesh.sourceFace[f] >= 0) {
      if (first[mesh.sourceFace[f]] < 0) first[mesh.sourceFace[f]] = mesh.sourceVertex[mesh.triangles[f][0]];
      for (int k = 0; k < 3; ++k)
        edges[mesh.sourceFace[f]].push_back({mesh.sourceVertex[mesh.triangles[f][k]],
                                             mesh.sourceVertex[mesh.triangles[f][(k + 1) % 3]]});
    }
  out.filledFaces.assign(baseFaces, {});
  for (int face = 0; face < baseFaces; ++face) {
    std::map<int, int> next;
    for (auto [a, b] : edges[face]) {
      const bool inner = std::find(edges[face].begin(), edges[face].end(), std::make_pair(b, a)) != edges[face].end();
      if (!inner) next[a] = b;
    }
    std::vector<int>& polygon = out.filledFaces[face];
    // From the fan's corner, so a reader fans the polygon as the input's was
    // (a polygon that is not flat has another area fanned from elsewhere).
    for (auto at = next.find(first[face]); at != next.end() && polygon.size() < next.size();
         at = next.find(at->second)) {
      polygon.push_back(at->first);
      if (at->second == polygon.front()) break;
    }
  }
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (mesh.sourceFace[f] < 0) {
      mesh.sourceFace[f] = static_cast<int>(out.filledFaces.size());
      out.filledFaces.push_back({mesh.sourceVertex[mesh.triangles[f][0]], mesh.sourceVertex[mesh.triangles[f][1]],
                                 mesh.sourceVertex[mesh.triangles[f][2]]});
    }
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
    if (out.holes.addedTriangles > 0) describeFilledSurface(out.unitedComponents > 0 ? out.unionMesh : input, out);
  }
  out.transform = normalizeToUnitDiagonal(out.mesh);
  return out;
}

}  // namespace plush
