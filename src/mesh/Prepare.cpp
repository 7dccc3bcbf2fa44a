#include "mesh/Prepare.h"

#include "seams/CentreSeams.h"

#include "mesh/Errors.h"
#include "mesh/MeshOrient.h"
#include "mesh/MeshTopology.h"
#include "parts/MeshUnion.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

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
  std::vector<TriMesh> parts = splitFaces(mesh, component, count);
  for (TriMesh& part : parts) {
    ensureFaceArrays(part);
    orientOutward(part, sourceName);
  }
  return parts;
}

// Each face of `mesh` by its source id (sourceFace >= 0) as the polygon the
// reader fanned into its triangles, corner first and in their orientation
// now (orientOutward swaps a triangle's last two corners, so the corner
// stays first); ids are sourceVertex. Empty when a face is no such fan (a
// VTK file's polygons are ear-cut, its vertex and line cells have ids too).
std::vector<std::vector<int>> fannedPolygons(const TriMesh& mesh, int faces) {
  std::vector<std::vector<int>> triangles(faces);
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (mesh.sourceFace[f] >= 0) triangles[mesh.sourceFace[f]].push_back(f);
  std::vector<std::vector<int>> polygons(faces);
  for (int face = 0; face < faces; ++face) {
    const std::vector<int>& fan = triangles[face];
    if (fan.empty()) return {};
    auto corner = [&](int k, int c) { return mesh.sourceVertex[mesh.triangles[fan[k]][c]]; };
    // Unflipped, triangle k is (c, v_k+1, v_k+2); flipped, (c, v_k+2, v_k+1).
    const bool flipped = fan.size() > 1 && corner(0, 1) == corner(1, 2);
    std::vector<int>& polygon = polygons[face];
    polygon = {corner(0, 0), corner(0, flipped ? 2 : 1)};
    for (std::size_t k = 0; k < fan.size(); ++k) {
      if (fan[k] != fan[0] + static_cast<int>(k) || corner(k, 0) != polygon.front() ||
          corner(k, flipped ? 2 : 1) != polygon.back())
        return {};
      polygon.push_back(corner(k, flipped ? 1 : 2));
    }
    if (flipped) std::reverse(polygon.begin() + 1, polygon.end());
  }
  return polygons;
}

// The closed surface as `base` (the mesh the sources refer to) plus the
// patches: base's vertices and faces in their order (a polygon as read,
// turned where the surface was turned outward), then the patches' vertices
// and triangles, which get the ids that follow as their sources. Where the
// sources do not describe base so (a VTK file's cells, its own source
// arrays), the surface is the mesh's own vertices and triangles instead,
// and the sources are renumbered to them.
void describeFilledSurface(const TriMesh& base, PreparedMesh& out) {
  TriMesh& mesh = out.mesh;
  bool vertexIds = true;
  for (int v = 0; v < mesh.numVertices() && vertexIds; ++v) {
    const int s = mesh.sourceVertex[v];
    vertexIds = s < 0 || (s < base.numVertices() && base.positions[s] == mesh.positions[v]);
  }
  if (vertexIds) {
    out.filledPositions = base.positions;
    for (int v = 0; v < mesh.numVertices(); ++v)
      if (mesh.sourceVertex[v] < 0) {
        mesh.sourceVertex[v] = static_cast<int>(out.filledPositions.size());
        out.filledPositions.push_back(mesh.positions[v]);
      }
  } else {
    out.filledPositions = mesh.positions;
    for (int v = 0; v < mesh.numVertices(); ++v) mesh.sourceVertex[v] = v;
  }
  int baseFaces = 0;
  for (int s : mesh.sourceFace) baseFaces = std::max(baseFaces, s + 1);
  out.filledFaces = vertexIds ? fannedPolygons(mesh, baseFaces) : std::vector<std::vector<int>>();
  if (out.filledFaces.empty() && baseFaces > 0)
    for (int f = 0; f < mesh.numTriangles(); ++f) mesh.sourceFace[f] = -1;  // every triangle a face of its own
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (mesh.sourceFace[f] < 0) {
      mesh.sourceFace[f] = static_cast<int>(out.filledFaces.size());
      out.filledFaces.push_back({mesh.sourceVertex[mesh.triangles[f][0]], mesh.sourceVertex[mesh.triangles[f][1]],
                                 mesh.sourceVertex[mesh.triangles[f][2]]});
    }
}

// The mesh made symmetric about its mirror plane, if it has one: the
// pattern then refers to the symmetric surface (symmetric.obj), whose
// polygons number as its symmetry says, labels carried from the mesh.
void makeSymmetric(CentreSeamMode mode, PreparedMesh& out) {
  const std::optional<MirrorPlane> plane = centreSeamPlane(out.mesh, mode, &out.mirrorPlanes);
  if (!plane) return;
  out.mirrorResidual = plane->meanError;
  std::optional<SymmetricSurface> surface = symmetricSurface(out.mesh, *plane, &out.symmetryRefusal);
  if (!surface) return;
  out.symmetry = surface->symmetry;
  out.mesh = std::move(surface->mesh);
  out.filledPositions.clear();
  for (const Eigen::Vector3d& p : out.mesh.positions) out.filledPositions.push_back(out.transform.toOriginal(p));
  out.filledFaces = std::move(surface->polygons);
  out.surfaceFile = "symmetric.obj";
}

}  // namespace

std::string describeSymmetry(bool symmetric, double residual, const std::string& refusal) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  if (symmetric)
    out << "mirror-symmetric: the mirror plane leaves a residual of " << 100.0 * residual
        << " % of the diagonal (symmetric below " << 100.0 * kSymmetricResidual << " %); the half in front of it "
        << "was mirrored onto the other, and the pattern's faces and vertices are those of symmetric.obj";
  else if (!refusal.empty())
    out << "the model has a mirror plane (residual " << 100.0 * residual
        << " % of the diagonal) but is patterned as it is: " << refusal;
  return out.str();
}

PreparedMesh prepareMesh(const TriMesh& input, const std::string& sourceName,
                         const PrepareOptions& options) {
  PreparedMesh out;
  CheckOptions check;
  check.fillHoles = options.fillHoles;
  check.checkSelfIntersections = options.checkSelfIntersections && !options.wrap;
  check.wrap = options.wrap;
  out.report = checkMesh(input, sourceName, check);
  TriMesh mesh = input;
  if (options.wrap) {
    // Only a mesh with nothing to wrap (empty, non-finite) is refused.
    if (out.report.hasFatal()) throw InvalidInput(out.report.refusal());
    WrapResult wrapped = wrapSurface(input, sourceName, options.wrapOptions);
    const MeshCheckReport after = checkMesh(wrapped.mesh, sourceName + " (wrapped)", {false, false});
    if (after.hasFatal()) throw SolverFailure("the wrap is not a closed 2-manifold: " + after.refusal());
    mesh = std::move(wrapped.mesh);
    out.wrap = wrapped.figures;
  } else if (options.unionComponents && onlySeveralComponents(out.report)) {
    // Each component closed (the check found nothing else fatal): their
    // union is the model, and the pattern refers to it.
    const std::vector<TriMesh> parts = splitComponents(input, sourceName);
    LabelledUnion united;
    try {
      united = labelledUnion(parts, meanEdgeLength(input));
    } catch (const SolverFailure& e) {
      throw InvalidInput(sourceName + ": its " + std::to_string(parts.size()) +
                         " components could not be unioned into one surface (" + e.what() +
                         "; run again with --wrap to wrap them into one)");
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
  if (out.wrap) out.wrapped = out.mesh;
  if (out.report.boundaryEdges > 0 && options.fillHoles && !options.wrap) {
    out.holes = fillHoles(out.mesh);
    // Filling must leave a closed surface, or the later stages would see an open one.
    const MeshCheckReport after = checkMesh(out.mesh, sourceName, {false, false});
    if (after.hasFatal())
      throw InvalidInput(sourceName + ": hole filling did not give a closed manifold surface: " +
                         after.refusal() + " (run again with --wrap instead of --fill-holes)");
    out.flippedTriangles += orientOutward(out.mesh, sourceName);
    if (out.holes.addedTriangles > 0) describeFilledSurface(out.unitedComponents > 0 ? out.unionMesh : input, out);
  }
  // After the filled surface is described: it reads the readers' fans by their first corner.
  rotateToLeastCorner(out.mesh);
  out.transform = normalizeToUnitDiagonal(out.mesh);
  if (out.holes.addedTriangles > 0) out.surfaceFile = "filled.obj";
  if (options.mirror != CentreSeamMode::Off) makeSymmetric(options.mirror, out);
  return out;
}

}  // namespace plush
