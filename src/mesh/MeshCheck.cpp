#include "mesh/MeshCheck.h"

#include "mesh/Errors.h"
#include "mesh/MeshOrient.h"
#include "mesh/MeshRepair.h"
#include "mesh/MeshTopology.h"
#include "mesh/UnionFind.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace plush {
namespace {

const std::string kWrapHint = "run again with --wrap to wrap it into a closed surface";

std::string plural(long long n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void add(MeshCheckReport& r, std::string kind, long long count, std::string description,
         std::string example, Severity severity, std::string hint = {}) {
  r.problems.push_back({std::move(kind), std::move(description), std::move(example), count,
                        severity, std::move(hint)});
}

}  // namespace

bool MeshCheckReport::hasFatal() const {
  for (const auto& p : problems)
    if (p.severity == Severity::Fatal) return true;
  return false;
}

int MeshCheckReport::genus() const {
  if (hasFatal() || boundaryEdges > 0 || components != 1) return -1;
  return (2 - eulerCharacteristic) / 2;
}

std::string MeshCheckReport::text() const {
  std::ostringstream s;
  s << source << "\n";
  s << "  vertices " << vertices << ", triangles " << triangles << ", edges " << edges << "\n";
  s << "  components " << components << ", boundary loops " << boundaryLoops
    << ", Euler characteristic " << eulerCharacteristic;
  if (genus() >= 0) s << ", genus " << genus();
  s << "\n";
  s << "  bounding box [" << bboxMin.transpose() << "] .. [" << bboxMax.transpose() << "]\n";
  if (selfIntersections >= 0) s << "  self-intersecting face pairs " << selfIntersections << "\n";
  if (problems.empty()) s << "  no problems found\n";
  for (const auto& p : problems) {
    const char* tag = p.severity == Severity::Fatal ? "error" : p.severity == Severity::Warning ? "warning" : "note";
    s << "  " << tag << ": " << p.description;
    if (!p.example.empty()) s << ", " << p.example;
    s << "\n";
    if (!p.hint.empty()) s << "    hint: " << p.hint << "\n";
  }
  s << (hasFatal() ? "  verdict: refused\n" : "  verdict: usable\n");
  return s.str();
}

std::string MeshCheckReport::refusal() const {
  std::ostringstream s;
  bool first = true;
  for (const auto& p : problems) {
    if (p.severity != Severity::Fatal) continue;
    s << (first ? "" : "\n") << source << ": " << p.description;
    if (!p.example.empty()) s << ", " << p.example;
    if (!p.hint.empty()) s << " (" << p.hint << ")";
    first = false;
  }
  return s.str();
}

MeshCheckReport checkMesh(const TriMesh& mesh, const std::string& sourceName,
                          const CheckOptions& options) {
  MeshCheckReport r;
  r.source = sourceName;
  r.vertices = mesh.numVertices();
  r.triangles = mesh.numTriangles();
  if (r.vertices == 0 || r.triangles == 0) {
    add(r, "empty", 0,
        "the mesh is empty (" + plural(r.vertices, "vertex", "vertices") + ", " +
            plural(r.triangles, "face", "faces") + ")",
        "", Severity::Fatal);
    return r;
  }

  // Non-finite coordinates make every later number meaningless: stop here.
  long long nonFinite = 0;
  int firstNonFinite = -1;
  for (int v = 0; v < r.vertices; ++v)
    if (!mesh.positions[v].allFinite()) {
      if (firstNonFinite < 0) firstNonFinite = v;
      ++nonFinite;
    }
  if (nonFinite > 0) {
    std::ostringstream ex;
    ex << "e.g. vertex " << firstNonFinite << " at (" << mesh.positions[firstNonFinite].transpose()
       << ")";
    add(r, "non-finite", nonFinite,
        plural(nonFinite, "vertex has", "vertices have") + " a non-finite coordinate (NaN or infinity)",
        ex.str(), Severity::Fatal);
    return r;
  }

  const MeshTopology topo = buildTopology(mesh);
  r.edges = topo.numEdges();

  std::vector<char> referenced(r.vertices, 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) referenced[v] = 1;
  r.bboxMin = Eigen::Vector3d::Constant(INFINITY);
  r.bboxMax = Eigen::Vector3d::Constant(-INFINITY);
  int firstUnreferenced = -1;
  for (int v = 0; v < r.vertices; ++v) {
    if (!referenced[v]) {
      if (firstUnreferenced < 0) firstUnreferenced = v;
      ++r.unreferencedVertices;
      continue;
    }
    r.bboxMin = r.bboxMin.cwiseMin(mesh.positions[v]);
    r.bboxMax = r.bboxMax.cwiseMax(mesh.positions[v]);
  }
  // Coordinates far beyond any model's (in any unit) overflow the exact
  // predicates of the later stages (GMP under the skeleton): refused.
  const double largest = std::max(r.bboxMin.cwiseAbs().maxCoeff(), r.bboxMax.cwiseAbs().maxCoeff());
  if (largest > kLargestCoordinate) {
    int far = 0;
    for (int v = 0; v < r.vertices; ++v)
      if (referenced[v] && mesh.positions[v].cwiseAbs().maxCoeff() > kLargestCoordinate) {
        far = v;
        break;
      }
    std::ostringstream what, ex;
    what << "its coordinates reach " << largest << ", beyond the +-" << kLargestCoordinate << " PlushLab works in";
    ex << "e.g. vertex " << far << " at (" << mesh.positions[far].transpose() << ")";
    add(r, "coordinate-range", 1, what.str(), ex.str(), Severity::Fatal,
        "scale the model down in a mesh editor (any unit will do: the pattern is scaled to --size)");
    return r;
  }
  const double diagonal = (r.bboxMax - r.bboxMin).norm();
  if (r.unreferencedVertices > 0)
    add(r, "unreferenced-vertex", r.unreferencedVertices,
        plural(r.unreferencedVertices, "vertex is", "vertices are") + " used by no face and will be dropped",
        "e.g. vertex " + std::to_string(firstUnreferenced), Severity::Note);

  // Degenerate faces: a repeated corner, or an area that vanishes at the mesh's scale.
  long long degenerate = 0;
  int firstDegenerate = -1;
  const double minDoubleArea = 1e-12 * diagonal * diagonal;
  for (int f = 0; f < r.triangles; ++f) {
    const auto& t = mesh.triangles[f];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    const double doubleArea = (mesh.positions[t[1]] - mesh.positions[t[0]])
                                  .cross(mesh.positions[t[2]] - mesh.positions[t[0]])
                                  .norm();
    if (repeated || !(doubleArea > minDoubleArea)) {
      if (firstDegenerate < 0) firstDegenerate = f;
      ++degenerate;
    }
  }
  if (degenerate > 0) {
    const auto& t = mesh.triangles[firstDegenerate];
    add(r, "degenerate-face", degenerate,
        plural(degenerate, "face is", "faces are") + " degenerate (zero area or a repeated corner)",
        "e.g. face " + std::to_string(firstDegenerate) + " (vertices " + std::to_string(t[0]) + ", " +
            std::to_string(t[1]) + ", " + std::to_string(t[2]) + ")",
        Severity::Fatal, "remove or collapse these faces in a mesh editor, or " + kWrapHint);
  }

  // Edges: boundary (one face) and non-manifold (more than two faces).
  long long nonManifoldEdges = 0;
  int firstNonManifoldEdge = -1;
  UnionFind boundaryVertices(r.vertices);
  std::vector<char> onBoundary(r.vertices, 0);
  int firstBoundaryEdge = -1;
  for (int e = 0; e < r.edges; ++e) {
    const std::size_t n = topo.edgeFaces[e].size();
    if (n == 1) {
      if (firstBoundaryEdge < 0) firstBoundaryEdge = e;
      ++r.boundaryEdges;
      boundaryVertices.unite(topo.edges[e][0], topo.edges[e][1]);
      onBoundary[topo.edges[e][0]] = onBoundary[topo.edges[e][1]] = 1;
    } else if (n > 2) {
      if (firstNonManifoldEdge < 0) firstNonManifoldEdge = e;
      ++nonManifoldEdges;
    }
  }
  for (int v = 0; v < r.vertices; ++v)
    if (onBoundary[v] && boundaryVertices.find(v) == v) ++r.boundaryLoops;
  if (nonManifoldEdges > 0) {
    const auto& e = topo.edges[firstNonManifoldEdge];
    const std::vector<int>& shared = topo.edgeFaces[firstNonManifoldEdge];
    // A count and the first few faces: an edge may have a hundred thousand.
    constexpr std::size_t kShown = 3;
    std::string faces;
    for (std::size_t i = 0; i < std::min(shared.size(), kShown); ++i)
      faces += (i == 0 ? "" : ", ") + std::to_string(shared[i]);
    if (shared.size() > kShown) faces += ", ...";
    add(r, "non-manifold-edge", nonManifoldEdges,
        plural(nonManifoldEdges, "edge is", "edges are") + " non-manifold (shared by more than two faces)",
        "e.g. edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) + " is shared by " +
            std::to_string(shared.size()) + " faces (" + faces + ")",
        Severity::Fatal, "PlushLab needs a 2-manifold surface; split or remove the extra faces, or " + kWrapHint);
  }

  // Non-manifold vertices: the faces around a vertex must form one fan.
  // Corners (face, vertex) are joined across every manifold edge; more than one
  // group of corners at a vertex means several fans meet there.
  UnionFind corners(3 * r.triangles);
  auto cornerOf = [&](int f, int v) {
    const auto& t = mesh.triangles[f];
    return 3 * f + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
  };
  for (int e = 0; e < r.edges; ++e) {
    if (topo.edgeFaces[e].size() != 2) continue;
    const int f = topo.edgeFaces[e][0], g = topo.edgeFaces[e][1];
    for (int v : topo.edges[e]) corners.unite(cornerOf(f, v), cornerOf(g, v));
  }
  long long nonManifoldVertices = 0;
  int firstNonManifoldVertex = -1;
  if (nonManifoldEdges == 0) {
    for (int v = 0; v < r.vertices; ++v) {
      const auto& faces = topo.vertexFaces[v];
      if (faces.empty()) continue;
      const int root = corners.find(cornerOf(faces[0], v));
      for (int f : faces)
        if (corners.find(cornerOf(f, v)) != root) {
          if (firstNonManifoldVertex < 0) firstNonManifoldVertex = v;
          ++nonManifoldVertices;
          break;
        }
    }
  }
  if (nonManifoldVertices > 0)
    add(r, "non-manifold-vertex", nonManifoldVertices,
        plural(nonManifoldVertices, "vertex is", "vertices are") +
            " non-manifold (several fans of faces meet there)",
        "e.g. vertex " + std::to_string(firstNonManifoldVertex), Severity::Fatal,
        "PlushLab needs a 2-manifold surface; duplicate the vertex for each fan, or " + kWrapHint);

  if (r.boundaryEdges > 0) {
    const auto& e = topo.edges[firstBoundaryEdge];
    add(r, "open-boundary", r.boundaryLoops,
        "the surface is open: " + plural(r.boundaryLoops, "hole", "holes") + " bounded by " +
            plural(r.boundaryEdges, "edge", "edges"),
        "e.g. boundary edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]),
        options.fillHoles ? Severity::Note : Severity::Fatal,
        options.fillHoles ? "the holes will be filled and faired"
                          : "run again with --fill-holes to close them with faired patches, or with --wrap to wrap the "
                            "mesh into a closed surface");
  }

  std::vector<int> componentOfFace;
  r.components = faceComponents(topo, r.triangles, componentOfFace);
  if (r.components > 1) {
    int exampleFace = 0;
    for (int f = 0; f < r.triangles; ++f)
      if (componentOfFace[f] == 1) { exampleFace = f; break; }
    add(r, "several-components", r.components,
        "the mesh has " + std::to_string(r.components) + " connected components",
        "e.g. face " + std::to_string(exampleFace) + " is not connected to face 0", Severity::Fatal,
        "closed components that overlap are unioned into one surface by plushlab pattern; components that do not "
        "touch must go in files of their own; or " + kWrapHint);
  }
  r.eulerCharacteristic = (r.vertices - r.unreferencedVertices) - r.edges + r.triangles;

  // Self-intersections need a consistently oriented manifold copy; open
  // boundaries and several components do not get in the way.
  bool intersectionTestPossible = true;
  for (const auto& p : r.problems)
    if (p.severity == Severity::Fatal && p.kind != "open-boundary" && p.kind != "several-components")
      intersectionTestPossible = false;
  if (options.checkSelfIntersections && intersectionTestPossible) {
    TriMesh oriented = mesh;
    try {
      orientOutward(oriented, sourceName);
      SelfIntersection si = findSelfIntersections(oriented);
      if (si.gaveUp) {
        // The faces around one vertex all have overlapping boxes: name the busiest.
        int busiest = 0;
        for (int v = 1; v < r.vertices; ++v)
          if (topo.vertexFaces[v].size() > topo.vertexFaces[busiest].size()) busiest = v;
        add(r, "self-intersection-unchecked", si.boxPairs,
            "self-intersections were not checked: more than " + std::to_string(si.boxPairs) +
                " pairs of faces lie close enough to need a test, too many to test in a reasonable time",
            "e.g. vertex " + std::to_string(busiest) + " is shared by " +
                std::to_string(topo.vertexFaces[busiest].size()) + " faces",
            Severity::Note,
            "the pattern is computed anyway; split polygons of many corners or fans of long thin faces in a mesh "
            "editor to have the mesh checked");
      }
      r.selfIntersections = si.gaveUp ? -1 : si.pairs;
      if (si.pairs > 0)
        add(r, "self-intersection", si.pairs,
            plural(si.pairs, "pair of faces intersects", "pairs of faces intersect"),
            "e.g. faces " + std::to_string(si.exampleA) + " and " + std::to_string(si.exampleB),
            Severity::Warning, "the pattern is computed on the surface, but the sewn toy may differ");
    } catch (const InvalidInput&) {
      add(r, "non-orientable", 1, "the surface is not orientable (a Moebius band)", "",
          Severity::Fatal, kWrapHint);
    }
  }
  if (options.wrap)
    for (MeshProblem& p : r.problems)
      if (p.severity == Severity::Fatal && p.kind != "empty" && p.kind != "non-finite") {
        p.severity = Severity::Note;
        p.hint = "the mesh will be wrapped into a closed surface";
      }
  return r;
}

}  // namespace plush
