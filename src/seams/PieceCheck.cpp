#include "seams/PieceCheck.h"

#include "fields/Laplacian.h"
#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/OverlapCheck.h"
#include "flatten/PolygonWidth.h"
#include "mesh/Errors.h"
#include "util/ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace plush {
namespace {
constexpr double kMaxClosingChange = 0.01;

// What the ARAP steps are judged by: the area-weighted mean distortion and
// the triangles kept at `minAreaRatio` of their area or less.
struct InteriorQuality {
  double meanDistortion = 0.0;
  int folded = 0;
};

// Relaxes the interior of `uv` (ARAP, outline held) when the harmonic one
// folds a triangle or stretches over `maxMeanDistortion`, step by step
// until it passes or a step neither unfolds a triangle nor lowers the mean
// distortion by 1 % (stopping only on a pass takes many more steps and
// hardly changes the patterns). A piece over 1.5 times the bound without
// folds is left as it is: ARAP does not bring such a piece under the bound,
// though it brings most of the closer ones under.
// `harmonic`: measureFlattening of `uv` as it comes. True when `uv` moved.
bool relaxWhereItHelps(const FlatteningProblem& problem, const TriMesh& disk, const FlatteningQuality& harmonic,
                       double maxMeanDistortion, double minAreaRatio, std::vector<Eigen::Vector2d>& uv) {
  InteriorQuality last;
  last.meanDistortion = harmonic.meanAreaDistortion;
  last.folded = static_cast<int>(std::count_if(harmonic.triangleAreaRatio.begin(), harmonic.triangleAreaRatio.end(),
                                               [&](double ratio) { return !(ratio > minAreaRatio); }));
  auto passes = [&](const InteriorQuality& q) { return q.folded == 0 && q.meanDistortion <= maxMeanDistortion; };
  if (passes(last) || (last.folded == 0 && last.meanDistortion > 1.5 * maxMeanDistortion)) return false;
  // The same sums as measureFlattening, with the 3D areas made once.
  std::vector<double> area3d(disk.numTriangles());
  for (int f = 0; f < disk.numTriangles(); ++f) area3d[f] = triangleArea(disk, f);
  auto judge = [&](const std::vector<Eigen::Vector2d>& at) {
    InteriorQuality q;
    double total = 0.0;
    for (int f = 0; f < disk.numTriangles(); ++f) {
      const double ratio = area3d[f] > 0 ? flatTriangleArea(at, disk.triangles[f]) / area3d[f] : 0.0;
      if (!(ratio > minAreaRatio)) ++q.folded;
      q.meanDistortion += area3d[f] * std::abs(ratio - 1.0);
      total += area3d[f];
    }
    if (total > 0) q.meanDistortion /= total;
    return q;
  };
  problem.relaxInterior(uv, kArapIterations, [&](const std::vector<Eigen::Vector2d>& at) {
    const InteriorQuality now = judge(at);
    const bool stalled = now.folded >= last.folded && now.meanDistortion > 0.99 * last.meanDistortion;
    last = now;
    return passes(now) || stalled;
  });
  return true;
}

}  // namespace

PieceVerdict checkPiece(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                        const std::vector<std::uint8_t>& seam, double maxAreaChange, double maxMeanDistortion,
                        double minAreaRatio, const SourceMesh* source, const InteriorFactor* inside,
                        bool keepFactor) {
  PieceVerdict v;
  const Patch patch = cutPiece(mesh, topo, faces, seam);
  if (!patch.isDisk()) {
    v.reason = "not a disk";
    return v;
  }
  Flattening flat;
  std::optional<FlatteningProblem> problem;
  try {
    problem.emplace(patch.mesh, patch.boundary[0],
                    CutFrom{source, &patch.globalFace, &patch.globalVertex, inside, keepFactor});
    flat = problem->extend(closeCurve(problem->boundaryLengths(), problem->boundaryTangents()));
  } catch (const SolverFailure&) {
    v.reason = "flattening failed";
    return v;
  }
  FlatteningQuality q = measureFlattening(patch.mesh, flat.uv);
  v.areaChange = q.areaChange;
  // The pattern closes all pieces together (one length per seam edge); a
  // piece that needs more than a little change to close on its own would
  // pull its neighbours and may fold then.
  if (flat.maxBoundaryLengthChange > kMaxClosingChange) {
    v.reason = "closing change " + std::to_string(flat.maxBoundaryLengthChange);
    v.overArea = true;
    return v;
  }
  // The harmonic interior folds or stretches too much: the ARAP interior
  // (what the fabric inside the same outline does) is judged instead. The
  // outline, and so the area change, stay as they are.
  if (q.areaChange <= maxAreaChange && relaxWhereItHelps(*problem, patch.mesh, q, maxMeanDistortion, minAreaRatio, flat.uv))
    q = measureFlattening(patch.mesh, flat.uv);
  // Only a failing piece lists its corners: the removal checks pieces by
  // the thousand and most have no flipped triangle.
  if (q.flippedTriangles > 0 || minAreaRatio > 0)
    for (int t = 0; t < patch.mesh.numTriangles(); ++t)
      if (!(q.triangleAreaRatio[t] > minAreaRatio))
        for (int corner : patch.mesh.triangles[t]) v.flippedCorners.push_back(patch.globalVertex[corner]);
  if (!v.flippedCorners.empty()) {
    v.reason = "flipped triangles";
    return v;
  }
  if (q.areaChange > maxAreaChange || q.meanAreaDistortion > maxMeanDistortion) {
    v.reason = "area change " + std::to_string(q.areaChange) + ", mean distortion " +
               std::to_string(q.meanAreaDistortion);
    v.overArea = true;
    return v;
  }
  std::vector<Eigen::Vector2d> outline;
  for (int b : patch.boundary[0]) outline.push_back(flat.uv[b]);
  if (!isSimplePolygon(outline)) {
    v.reason = "outline not simple";
    v.outlineCrosses = true;
    v.crossedOutline = std::move(outline);
    return v;
  }
  v.ok = true;
  v.width = narrowestWidth(outline);
  if (keepFactor) v.factor = problem->interiorFactor();
  return v;
}

std::vector<PieceVerdict> checkPieces(const TriMesh& mesh, const MeshTopology& topo, const PieceSet& pieces,
                                      const std::vector<std::uint8_t>& seam, double maxAreaChange,
                                      double maxMeanDistortion, double minAreaRatio, int threads,
                                      const SourceMesh* source) {
  std::vector<int> order(pieces.count());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return pieces.faces[a].size() > pieces.faces[b].size(); });
  std::vector<PieceVerdict> verdicts(pieces.count());
  parallelFor(pieces.count(), threads, [&](int k) {
    const int p = order[k];
    verdicts[p] =
        checkPiece(mesh, topo, pieces.faces[p], seam, maxAreaChange, maxMeanDistortion, minAreaRatio, source);
  });
  return verdicts;
}

}  // namespace plush
