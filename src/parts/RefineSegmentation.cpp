#include "parts/RefineSegmentation.h"

#include "parts/CreaseSplit.h"
#include "parts/FaceGraphCut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace plush {
namespace {

// The face across edge `e` from `f`, or -1.
int across(const MeshTopology& topo, int e, int f) {
  const auto& faces = topo.edgeFaces[e];
  if (faces.size() != 2) return -1;
  return faces[0] == f ? faces[1] : faces[0];
}

// One pair: relabels the band between parts a and b in `labels`.
void refinePair(const TriMesh& mesh, const MeshTopology& topo, int a, int b, const RefineOptions& options,
                std::vector<int>& labels) {
  const int n = mesh.numTriangles();
  // The smaller part's bounding-box diagonal.
  double area[2] = {0, 0};
  Eigen::Vector3d lo[2], hi[2];
  for (int k = 0; k < 2; ++k) lo[k] = Eigen::Vector3d::Constant(1e300), hi[k] = -lo[k];
  for (int f = 0; f < n; ++f) {
    const int k = labels[f] == a ? 0 : labels[f] == b ? 1 : -1;
    if (k < 0) continue;
    area[k] += triangleArea(mesh, f);
    for (int v : mesh.triangles[f]) lo[k] = lo[k].cwiseMin(mesh.positions[v]), hi[k] = hi[k].cwiseMax(mesh.positions[v]);
  }
  const int smaller = area[0] <= area[1] ? 0 : 1;
  const double reach = options.bandFraction * (hi[smaller] - lo[smaller]).norm();
  // The band: faces of a and b within `reach` of their common boundary,
  // measured between face centroids across shared edges.
  std::vector<char> inPair(n, 0);
  for (int f = 0; f < n; ++f) inPair[f] = labels[f] == a || labels[f] == b;
  std::vector<int> rim;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (faces.size() != 2) continue;
    const int la = labels[faces[0]], lb = labels[faces[1]];
    if ((la == a && lb == b) || (la == b && lb == a)) rim.insert(rim.end(), faces.begin(), faces.end());
  }
  if (rim.empty()) return;
  const std::vector<double> distance = faceDistances(mesh, topo, inPair, rim, reach);
  std::vector<int> band;
  for (int f = 0; f < n; ++f)
    if (std::isfinite(distance[f])) band.push_back(f);
  // The band's outer faces are tied to their part.
  std::vector<char> tie(n, 0);
  for (int f : band)
    for (int e : topo.faceEdges[f]) {
      const int g = across(topo, e, f);
      if (g < 0 || std::isfinite(distance[g])) continue;
      if (labels[g] == a) tie[f] |= 1;
      if (labels[g] == b) tie[f] |= 2;
    }
  FaceSideCosts sides;
  if (options.labelCost) {
    sides.source.assign(n, 0.0), sides.sink.assign(n, 0.0);
    for (int f : band) sides.source[f] = options.labelCost(f, a), sides.sink[f] = options.labelCost(f, b);
  }
  const FaceCut cut = minimumFaceCut(mesh, topo, band, tie, {options.concaveMu, options.convexMu},
                                     options.labelCost ? &sides : nullptr);
  for (int f : band) labels[f] = cut.sourceSide[f] ? a : b;
}

}  // namespace

std::vector<int> refinePartBoundaries(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                      const RefineOptions& options) {
  std::vector<int> labels = facePart;
  std::set<std::pair<int, int>> pairs;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const auto& faces = topo.edgeFaces[e];
    if (faces.size() == 2 && labels[faces[0]] != labels[faces[1]])
      pairs.insert(std::minmax(labels[faces[0]], labels[faces[1]]));
  }
  for (const auto& [a, b] : pairs) refinePair(mesh, topo, a, b, options, labels);
  return labels;
}

std::vector<int> refineParts(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart) {
  // A second, finer pass finds the small protrusions (ears, snouts) whose
  // tips the first pass's five ends missed: more ends, smaller seed discs,
  // a stricter crease share.
  CreaseSplitOptions fine;
  fine.ends = 20;
  fine.seedFraction = 0.03;
  fine.minCreaseShare = 0.7;
  const std::vector<int> split = splitPartsAtCreases(mesh, topo, splitPartsAtCreases(mesh, topo, facePart), fine);
  return refinePartBoundaries(mesh, topo, split);
}

namespace {

// The area where `a` agrees with `b` once each part of `a` is mapped to the
// label of `b` it overlaps most, over the total.
double oneWayAgreement(const TriMesh& mesh, const std::vector<int>& a, const std::vector<int>& b) {
  std::map<std::pair<int, int>, double> overlap;
  double total = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double area = triangleArea(mesh, f);
    overlap[{a[f], b[f]}] += area;
    total += area;
  }
  std::map<int, double> best;  // part of a -> its largest overlap
  for (const auto& [key, area] : overlap) best[key.first] = std::max(best[key.first], area);
  double agreed = 0;
  for (const auto& [part, area] : best) agreed += area;
  return total > 0 ? agreed / total : 1.0;
}

}  // namespace

double labelAgreement(const TriMesh& mesh, const std::vector<int>& predicted, const std::vector<int>& truth) {
  // Both ways, so that neither splitting a part nor merging two pays.
  return std::min(oneWayAgreement(mesh, predicted, truth), oneWayAgreement(mesh, truth, predicted));
}

}  // namespace plush
