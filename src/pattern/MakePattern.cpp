#include "pattern/MakePattern.h"

#include "flatten/OverlapCheck.h"
#include "seams/Pieces.h"
#include "seams/SeamCandidates.h"
#include "seams/SegmentationParts.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace plush {
namespace {
constexpr int kMaxRecutRounds = 5;
// A seam may come out this much longer or shorter than on the toy before the
// piece is cut again (the removal allows 1 % when a piece closes alone).
constexpr double kMaxStretch = 0.03;
}  // namespace

PatternResult makePattern(const PatternRequest& r) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  };
  const TriMesh& mesh = *r.mesh;
  const MeshTopology topo = buildTopology(mesh);
  PatternResult result;
  std::map<std::string, double> timing;

  auto t = Clock::now();
  std::vector<int> facePart;
  if (r.segmentation) {
    SegmentationOptions options;
    options.clusters = r.segmentationClusters;
    options.smoothing = r.segmentationSmoothing;
    facePart = segmentParts(mesh, options).facePart;
  }
  timing["segmentation"] = seconds(t);

  t = Clock::now();
  SeamCandidateInput candidates;
  candidates.mesh = &mesh;
  candidates.topo = &topo;
  candidates.w = r.w;
  candidates.extremePoints = r.extremePoints;
  candidates.facePart = facePart;
  candidates.threads = r.threads;
  result.candidateKinds = buildSeamCandidates(candidates).edgeKinds;
  timing["seam_candidates"] = seconds(t);

  // Shortest paths zig-zag along the mesh edges. The candidates are pulled
  // taut on the surface and the mesh refined along them before the removal,
  // so the removal judges the pieces as they will be cut (a jagged outline
  // flattens more easily than a smooth one).
  t = Clock::now();
  const SmoothedSeamMesh candidateMesh = r.smoothSeams ? smoothSeams(mesh, topo, result.candidateKinds, r.w, r.extremePoints)
                                                       : seamsOnEdges(mesh, topo, result.candidateKinds, r.w);
  timing["seam_smoothing"] = seconds(t);

  t = Clock::now();
  std::vector<std::uint8_t> kept = candidateMesh.kinds;
  result.removal = removeSeamsGreedily(candidateMesh.mesh, candidateMesh.topo, candidateMesh.w, r.extremePoints, kept,
                                       r.removal);
  timing["seam_removal"] = seconds(t);

  // What the removal kept (and the cuts it added) is pulled taut once more:
  // the segments are longer now, joined where removed seams met them.
  // Pieces that no longer pass keep their seams on the edges.
  t = Clock::now();
  SmoothSeamsOptions finalSmoothing;
  finalSmoothing.verifyPieces = true;
  finalSmoothing.maxAreaChange = r.removal.maxAreaChange;
  finalSmoothing.maxMeanDistortion = r.removal.maxMeanDistortion;
  finalSmoothing.threads = r.threads;
  finalSmoothing.passes = 4;
  SmoothedSeamMesh smoothed =
      r.smoothSeams ? smoothSeams(candidateMesh.mesh, candidateMesh.topo, kept, candidateMesh.w, r.extremePoints, finalSmoothing)
                    : seamsOnEdges(candidateMesh.mesh, candidateMesh.topo, kept, candidateMesh.w);
  const TriMesh& seamMesh = smoothed.mesh;
  const MeshTopology& seamTopo = smoothed.topo;
  timing["seam_smoothing"] += seconds(t);

  t = Clock::now();
  PatternInput assembly;
  assembly.mesh = &seamMesh;
  assembly.topo = &seamTopo;
  assembly.transform = r.transform;
  assembly.edgeKinds = smoothed.kinds;
  assembly.w = smoothed.w;
  assembly.nodes = r.extremePoints;
  assembly.meshName = r.meshName;
  assembly.inputVertices = r.inputVertices;
  assembly.inputFaces = r.inputFaces;
  // The joint closing moves each piece a little from the flattening the
  // removal accepted; a piece that comes out folded, self-touching or over h
  // gets a seam back (a cut through it) and the pattern is assembled again.
  for (int round = 0;; ++round) {
    result.pattern = assemblePattern(assembly, r.layout);
    PieceSet pieces = findPieces(seamTopo, seamMesh.numTriangles(), assembly.edgeKinds);
    bool recut = false;
    for (std::size_t p = 0; p < result.pattern.pieces.size() && round <= kMaxRecutRounds; ++p) {
      const PatternPiece& piece = result.pattern.pieces[p];
      std::vector<Eigen::Vector2d> outline;
      double stretch = 0.0;  // largest relative change of an outline edge from 3D
      for (std::size_t k = 0; k < piece.outline.size(); ++k) {
        const int a = piece.outline[k], b = piece.outline[(k + 1) % piece.outline.size()];
        outline.push_back(piece.vertices2d[a]);
        const double l3 = (piece.vertices3d[b] - piece.vertices3d[a]).norm();
        if (l3 > 0) stretch = std::max(stretch, std::abs((piece.vertices2d[b] - piece.vertices2d[a]).norm() - l3) / l3);
      }
      if (piece.flippedTriangles == 0 && piece.areaChange <= r.removal.maxAreaChange && stretch <= kMaxStretch &&
          isSimplePolygon(outline))
        continue;
      // The last round leaves no doubt: such a piece falls into its triangles.
      recut |= addCutThrough(seamMesh, seamTopo, smoothed.w, pieces.faces[p], assembly.edgeKinds, round == kMaxRecutRounds);
    }
    if (!recut) {
      result.seamMeshPiece = std::move(pieces.facePiece);
      break;
    }
    ++result.recutRounds;
  }
  result.seamMeshKinds = assembly.edgeKinds;
  result.pattern.candidateZigZagRatio =
      candidateMesh.lengthTaut > 0 ? candidateMesh.lengthOnEdges / candidateMesh.lengthTaut : 1.0;
  result.pattern.zigZagRatio = smoothed.lengthTaut > 0 ? smoothed.lengthShipped / smoothed.lengthTaut : 1.0;
  result.seamMesh = std::move(smoothed.mesh);
  timing["flatten_and_layout"] = seconds(t);
  result.pattern.seconds = timing;
  return result;
}

}  // namespace plush
