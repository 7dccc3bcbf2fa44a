#include "parts/CreaseSplit.h"

#include "parts/FaceGraphCut.h"
#include "seams/Pieces.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>

namespace plush {
namespace {

int farthest(const std::vector<int>& region, const std::vector<double>& d) {
  int best = region.front();
  for (int f : region)
    if (d[f] > d[best] && std::isfinite(d[f])) best = f;
  return best;
}

double area(const TriMesh& mesh, const std::vector<int>& faces) {
  double a = 0;
  for (int f : faces) a += triangleArea(mesh, f);
  return a;
}

// Both sides large enough, and most of the cut's length on concave creases.
bool acceptable(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& region, const FaceCut& cut,
                const std::vector<int>& labels, double minArea, double creaseCos, double minCreaseShare) {
  double sourceArea = 0, sinkArea = 0, length = 0, onCrease = 0;
  for (int f : region) {
    (cut.sourceSide[f] ? sourceArea : sinkArea) += triangleArea(mesh, f);
    if (!cut.sourceSide[f]) continue;
    for (int e : topo.faceEdges[f]) {
      const auto& faces = topo.edgeFaces[e];
      if (faces.size() != 2) continue;
      const int g = faces[0] == f ? faces[1] : faces[0];
      if (cut.sourceSide[g] || labels[g] != labels[f]) continue;
      const double l = (mesh.positions[topo.edges[e][0]] - mesh.positions[topo.edges[e][1]]).norm();
      length += l;
      if (isConcaveEdge(mesh, topo, e) && foldCosine(mesh, topo, e) < creaseCos) onCrease += l;
    }
  }
  return sourceArea >= minArea && sinkArea >= minArea && length > 0 && onCrease >= minCreaseShare * length;
}

}  // namespace

std::vector<int> splitPartsAtCreases(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                     const CreaseSplitOptions& options) {
  const int n = mesh.numTriangles();
  std::vector<int> labels = facePart;
  if (n == 0) return labels;
  int nextLabel = *std::max_element(labels.begin(), labels.end()) + 1;
  const double total = surfaceArea(mesh);
  const double minArea = options.minPartArea * total;
  const double creaseCos = std::cos(options.creaseDegrees * M_PI / 180.0);

  std::vector<std::uint8_t> between(topo.numEdges(), 0);
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    between[e] = faces.size() == 2 && labels[faces[0]] != labels[faces[1]];
  }
  std::deque<std::vector<int>> work;
  for (auto& faces : findPieces(topo, n, between).faces) work.push_back(std::move(faces));
  std::vector<char> in(n, 0), tie(n, 0);
  while (!work.empty()) {
    const std::vector<int> region = std::move(work.front());
    work.pop_front();
    if (area(mesh, region) < 2 * minArea) continue;
    for (int f : region) in[f] = 1;
    // Far ends by farthest-point sampling; each in turn against the others,
    // as seed discs tied to either side. Of the cuts that run along creases
    // the cheapest is kept.
    std::vector<int> ends{farthest(region, faceDistances(mesh, topo, in, {region.front()}))};
    std::vector<std::vector<double>> fromEnd{faceDistances(mesh, topo, in, {ends.front()})};
    std::vector<double> nearest = fromEnd.front();
    while (static_cast<int>(ends.size()) < std::max(2, options.ends)) {
      ends.push_back(farthest(region, nearest));
      fromEnd.push_back(faceDistances(mesh, topo, in, {ends.back()}));
      for (int f : region) nearest[f] = std::min(nearest[f], fromEnd.back()[f]);
    }
    // Seed discs: the faces within seedFraction of the extent of their nearest end.
    const double seed = options.seedFraction * fromEnd[0][ends[1]];
    std::vector<int> disc(n, -1);
    for (int f : region)
      for (std::size_t j = 0; j < ends.size(); ++j)
        if (fromEnd[j][f] <= seed && (disc[f] < 0 || fromEnd[j][f] < fromEnd[disc[f]][f])) disc[f] = static_cast<int>(j);
    FaceCut best;
    best.cost = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ends.size(); ++i) {
      for (int f : region) tie[f] = disc[f] < 0 ? 0 : disc[f] == static_cast<int>(i) ? 1 : 2;
      FaceCut cut = minimumFaceCut(mesh, topo, region, tie);
      if (cut.cost < best.cost && acceptable(mesh, topo, region, cut, labels, minArea, creaseCos, options.minCreaseShare))
        best = std::move(cut);
    }
    for (int f : region) tie[f] = 0;
    if (!std::isfinite(best.cost)) {
      for (int f : region) in[f] = 0;
      continue;
    }
    // The cut's edges separate parts from now on. The source side keeps the
    // label; every other connected piece of the region (a cut may leave a
    // side in two, when what it cut off joined them) gets a new one.
    for (int f : region)
      for (int e : topo.faceEdges[f])
        for (int g : topo.edgeFaces[e])
          if (in[g] && best.sourceSide[g] != best.sourceSide[f]) between[e] = 1;
    std::vector<std::vector<int>> pieces;
    for (auto& piece : findPieces(topo, n, between).faces)
      if (in[piece.front()]) pieces.push_back(std::move(piece));
    for (int f : region) in[f] = 0;
    bool sourceLabelled = false;
    for (auto& piece : pieces) {
      const bool keep = best.sourceSide[piece.front()] && !sourceLabelled;
      sourceLabelled = sourceLabelled || keep;
      if (!keep) {
        const int label = nextLabel++;
        for (int f : piece) labels[f] = label;
      }
      work.push_back(std::move(piece));
    }
  }
  return labels;
}

}  // namespace plush
