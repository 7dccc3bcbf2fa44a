#include "templates/TemplateSeams.h"

#include "mesh/Errors.h"
#include "parts/Componentize.h"
#include "seams/SeamGraph.h"
#include "seams/ShortestPaths.h"
#include "templates/MakeTemplates.h"
#include "templates/SeamMapping.h"
#include "templates/SphericalMap.h"

#include <algorithm>
#include <mutex>
#include <set>

namespace plush {
namespace {

double ownArea(const PartComponent& c) {
  double area = 0.0;
  for (int f = 0; f < c.partFaces; ++f) area += triangleArea(c.mesh, f);
  return area;
}

double pathLength(const std::vector<int>& path, const std::vector<double>& length) {
  double sum = 0.0;
  for (int e : path) sum += length[e];
  return sum;
}

// The mapped seams of one component traced on the model: runs of points on
// the part's own faces become vertex paths inside the part; run ends are
// joined to the part's border or to another run when one is near.
std::set<int> traceOnModel(const MeshTopology& topo, const std::vector<double>& length, const TriMesh& mesh,
                           const PartComponent& c, const std::vector<std::vector<int>>& borderLoops,
                           const std::vector<std::vector<SurfacePoint>>& mapped, double joinLength) {
  std::vector<char> allowed(mesh.numVertices(), 0);
  for (int f = 0; f < c.partFaces; ++f)
    for (int v : mesh.triangles[c.mesh.sourceFace[f]]) allowed[v] = 1;
  std::vector<int> border;
  for (const auto& loop : borderLoops)
    for (int v : loop) border.push_back(c.mesh.sourceVertex[v]);
  const std::vector<std::uint8_t> none(topo.numEdges(), 0);

  std::vector<std::vector<int>> runs;  // model vertices
  for (const auto& seam : mapped) {
    std::vector<int> run;
    auto close = [&] {
      if (run.size() >= 2) runs.push_back(run);
      run.clear();
    };
    for (const SurfacePoint& p : seam) {
      if (p.face < 0 || p.face >= c.partFaces) {
        close();
        continue;
      }
      int corner = 0;
      p.barycentric.maxCoeff(&corner);
      const int v = mesh.triangles[c.mesh.sourceFace[p.face]][corner];
      if (run.empty() || run.back() != v) run.push_back(v);
    }
    close();
  }
  std::vector<std::set<int>> runEdges(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t k = 0; k + 1 < runs[r].size(); ++k)
      for (int e : shortestPathBetweenSets(topo, length, {runs[r][k]}, {runs[r][k + 1]}, allowed, none))
        runEdges[r].insert(e);
  std::set<int> edges;
  for (const auto& s : runEdges) edges.insert(s.begin(), s.end());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].front() == runs[r].back()) continue;  // a loop has no ends
    std::vector<int> targets = border;
    for (std::size_t o = 0; o < runs.size(); ++o)
      if (o != r)
        for (int e : runEdges[o]) targets.insert(targets.end(), topo.edges[e].begin(), topo.edges[e].end());
    for (int end : {runs[r].front(), runs[r].back()}) {
      if (std::find(targets.begin(), targets.end(), end) != targets.end()) continue;
      const std::vector<int> join = shortestPathBetweenSets(topo, length, {end}, targets, allowed, none);
      if (!join.empty() && pathLength(join, length) <= joinLength) edges.insert(join.begin(), join.end());
    }
  }
  return edges;
}

}  // namespace

std::vector<std::vector<Eigen::Vector3d>> linePoints(const TriMesh& mesh, const std::vector<std::vector<int>>& loops) {
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (const auto& loop : loops) {
    std::vector<Eigen::Vector3d> points;
    for (int v : loop) points.push_back(mesh.positions[v]);
    out.push_back(std::move(points));
  }
  return out;
}

TemplateLibrary indexTemplates(std::vector<SeamTemplate> templates) {
  TemplateLibrary library;
  for (const SeamTemplate& t : templates) {
    library.descriptors.push_back(describeComponent(t.mesh, linePoints(t.mesh, t.structureLines)));
    if (static_cast<int>(t.sphere.size()) == t.mesh.numVertices()) {
      library.spheres.push_back(t.sphere);
      continue;
    }
    SphericalMap sphere = sphericalMap(t.mesh);
    if (sphere.flippedTriangles || sphere.foldedVertices)
      throw SolverFailure("template " + t.name + ": its sphere map folds (" + std::to_string(sphere.flippedTriangles) +
                          " flipped triangles)");
    library.spheres.push_back(std::move(sphere.onSphere));
  }
  library.templates = std::move(templates);
  return library;
}

std::shared_ptr<const TemplateLibrary> loadTemplateLibrary(const std::string& directory) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const TemplateLibrary>> loaded;
  const std::string dir = directory.empty() ? defaultTemplateDirectory() : directory;
  std::lock_guard<std::mutex> lock(mutex);
  auto& library = loaded[dir];
  if (!library) library = std::make_shared<const TemplateLibrary>(indexTemplates(readTemplateLibrary(dir)));
  return library;
}

TemplateSeamResult templateSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                 const TemplateLibrary& library, const TemplateSeamOptions& options) {
  for (const auto& [part, name] : options.choices) {
    const auto& t = library.templates;
    if (std::none_of(t.begin(), t.end(), [&](const SeamTemplate& s) { return s.name == name; }))
      throw InvalidInput("template choice for part " + std::to_string(part) + ": no template named \"" + name +
                         "\" in the library of " + std::to_string(t.size()));
  }
  TemplateSeamResult result;
  result.edgeKinds.assign(topo.numEdges(), 0);
  const std::vector<double> length = edgeLengths(mesh, topo);
  const double meanEdge = meanEdgeLength(mesh);
  const double total = surfaceArea(mesh);
  for (const PartComponent& c : componentize(mesh, facePart)) {
    PartTemplate part;
    part.part = c.part;
    part.areaFraction = total > 0 ? ownArea(c) / total : 0.0;
    if (part.areaFraction < options.minAreaFraction) {
      part.note = "too small for a template";
      result.parts.push_back(part);
      continue;
    }
    const std::vector<std::vector<int>> loops = ownFacesBorder(c.mesh, c.partFaces);
    const ComponentDescriptor descriptor = describeComponent(c.mesh, linePoints(c.mesh, loops));
    part.best = retrieveTemplates(descriptor, library.descriptors, 4);
    TemplateMatch match = part.best.front();
    if (auto it = options.choices.find(c.part); it != options.choices.end()) {
      int index = 0;
      while (library.templates[index].name != it->second) ++index;
      match = bestMatch(descriptor, library.descriptors[index]);
      match.index = index;
    }
    part.chosen = match.index;
    SphericalMap sphere;
    try {
      sphere = sphericalMap(c.mesh);
    } catch (const InvalidInput& e) {
      part.note = std::string("no sphere map: ") + e.what();
      part.chosen = -1;
      result.parts.push_back(part);
      continue;
    }
    const SeamTemplate& chosen = library.templates[match.index];
    const MappableComponent from{&chosen.mesh, &library.spheres[match.index], &library.descriptors[match.index],
                                 &chosen.structureLines};
    const MappableComponent to{&c.mesh, &sphere.onSphere, &descriptor, &loops};
    const auto mapped = mapSeams(chosen.seams, from, to, alignSpheres(from, to, match));
    if (sphere.flippedTriangles || sphere.foldedVertices)
      part.note = "the part's sphere map folds at " + std::to_string(sphere.flippedTriangles) +
                  " triangles: its seams may be off there";
    const double joinLength = std::max(options.joinDistance * descriptor.frame.radius, 4.0 * meanEdge);
    for (int e : traceOnModel(topo, length, mesh, c, loops, mapped, joinLength)) {
      const auto& faces = topo.edgeFaces[e];
      if (faces.size() == 2 && facePart[faces[0]] != facePart[faces[1]]) continue;  // a part boundary already
      result.edgeKinds[e] |= kTemplate;
      ++part.seamEdges;
    }
    result.parts.push_back(part);
  }
  return result;
}

}  // namespace plush
