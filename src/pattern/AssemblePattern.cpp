#include "pattern/AssemblePattern.h"

#include "flatten/BoundaryFirstFlattening.h"
#include "flatten/Distortion.h"
#include "flatten/MassSpringFlattening.h"
#include "flatten/OverlapCheck.h"
#include "flatten/Unfolding.h"
#include "flatten/Untangle.h"
#include "mesh/Errors.h"
#include "pattern/JointClosing.h"
#include "seams/Pieces.h"
#include "seams/SeamGraph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace plush {
namespace {

// A piece's curve counts as closed up to this gap over its perimeter (the
// gap goes into its last edge: 0.03 mm on a 300 mm outline).
constexpr double kMaxClosingGap = 1e-4;

std::string seamType(std::uint8_t kinds, bool dart) {
  if (kinds & kTexture) return "texture";
  if (dart) return "dart";
  if (kinds & kSegmentation) return "segmentation";
  if (kinds & kTemplate) return "template";
  return "structural";
}

// The closed lengths extended inside, then the interior relaxed (ARAP, as
// the piece checks judge a piece whose harmonic interior folds or
// stretches), unless that folds more triangles; what still folds is
// untangled (flatten/Untangle.h).
Flattening relaxedExtension(const FlatteningProblem& problem, const TriMesh& disk, const std::vector<int>& loop,
                            const Eigen::VectorXd& lengths, const Eigen::MatrixXd& tangents) {
  Flattening flat = problem.extend(lengths, tangents);
  Flattening relaxed = flat;
  problem.relaxInterior(relaxed.uv, kArapIterations);
  const int relaxedFlips = measureFlattening(disk, relaxed.uv).flippedTriangles;
  const int flatFlips = measureFlattening(disk, flat.uv).flippedTriangles;
  Flattening& best = relaxedFlips <= flatFlips ? relaxed : flat;
  if (std::min(relaxedFlips, flatFlips) > 0) untangleFlips(disk, loop, best.uv);
  return best;
}

// Largest relative difference of a boundary edge of `uv` from `lengths`.
double largestLengthChange(const std::vector<Eigen::Vector2d>& uv, const std::vector<int>& loop,
                           const Eigen::VectorXd& lengths) {
  double largest = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const double l = lengths[static_cast<Eigen::Index>(k)];
    largest = std::max(largest, std::abs((uv[loop[(k + 1) % loop.size()]] - uv[loop[k]]).norm() - l) / l);
  }
  return largest;
}

}  // namespace

Pattern assemblePattern(const PatternInput& in, const PatternOptions& options, PieceSet* piecesOut) {
  const TriMesh& mesh = *in.mesh;
  const MeshTopology& topo = *in.topo;
  Pattern pattern;
  pattern.meshName = in.meshName;
  pattern.inputVertices = in.inputVertices;
  pattern.inputFaces = in.inputFaces;
  // Largest extent of the mesh, in mesh units; the input's is that / scale.
  Eigen::Vector3d lo = mesh.positions.front(), hi = lo;
  for (const auto& p : mesh.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double extent = (hi - lo).maxCoeff();
  pattern.mmPerUnit = options.targetSizeMm * in.transform.scale / extent;
  const double mmPerMeshUnit = options.targetSizeMm / extent;

  // Segments, with closed loops split in two so every seam side has two ends.
  std::vector<SeamSegment> segments = seamSegments(mesh, topo, in.edgeKinds, in.w, in.nodes);
  std::vector<int> edgeSegment(topo.numEdges(), -1);
  std::vector<char> endpoint(mesh.numVertices(), 0);
  std::vector<std::uint8_t> segmentKinds;
  for (const auto& s : segments) {
    const bool closed = s.vertices.front() == s.vertices.back() && s.edges.size() >= 2;
    const std::size_t half = closed ? s.edges.size() / 2 : s.edges.size();
    for (std::size_t i = 0; i < s.edges.size(); ++i)
      edgeSegment[s.edges[i]] = static_cast<int>(segmentKinds.size()) + (i >= half ? 1 : 0);
    endpoint[s.vertices.front()] = endpoint[s.vertices.back()] = 1;
    if (closed) endpoint[s.vertices[half]] = 1;
    segmentKinds.push_back(s.kinds);
    if (closed) segmentKinds.push_back(s.kinds);
  }

  // Pieces cut open and their flat boundary directions.
  PieceSet pieces = findPieces(topo, mesh.numTriangles(), in.edgeKinds);
  std::vector<std::unique_ptr<Patch>> patches;
  std::vector<std::unique_ptr<FlatteningProblem>> problems;
  std::vector<ClosingPiece> closing;
  std::map<int, int> column;  // seam edge -> column of the joint closing
  std::vector<int> columnEdge;
  for (const auto& faces : pieces.faces) {
    patches.push_back(std::make_unique<Patch>(cutPiece(mesh, topo, faces, in.edgeKinds)));
    const Patch& patch = *patches.back();
    if (!patch.isDisk())
      throw SolverFailure("piece " + std::to_string(patches.size()) + " is not a disk (" +
                          std::to_string(patch.boundary.size()) + " boundary loops)");
    problems.push_back(std::make_unique<FlatteningProblem>(patch.mesh, patch.boundary[0]));
    ClosingPiece cp;
    cp.tangents = problems.back()->boundaryTangents();
    cp.rigid = patch.mesh.numVertices() == static_cast<int>(patch.boundary[0].size());
    const auto& loop = patch.boundary[0];
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int e = edgeBetween(topo, patch.globalVertex[loop[k]], patch.globalVertex[loop[(k + 1) % loop.size()]]);
      if (e < 0 || edgeSegment[e] < 0) throw SolverFailure("a piece's outline leaves the seams");
      auto [it, inserted] = column.emplace(e, static_cast<int>(columnEdge.size()));
      if (inserted) columnEdge.push_back(e);
      cp.edge.push_back(it->second);
    }
    closing.push_back(std::move(cp));
  }
  Eigen::VectorXd rest(columnEdge.size());
  for (std::size_t c = 0; c < columnEdge.size(); ++c) {
    const auto& e = topo.edges[columnEdge[c]];
    rest[c] = (mesh.positions[e[0]] - mesh.positions[e[1]]).norm();
  }
  // Close jointly; a piece that folds (a small one pulled by its
  // neighbours) or goes over the area bound gets stiffer edges and turns
  // less, and the closing is solved again.
  Eigen::VectorXd stiffness = Eigen::VectorXd::Ones(rest.size());
  Eigen::VectorXd turnStiffness = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(patches.size()));
  std::vector<Flattening> flats(patches.size());
  std::vector<Eigen::VectorXd> closedLengths(patches.size());
  std::vector<char> closedJointly(patches.size(), 0);  // in the last attempt
  for (int attempt = 0; attempt < 6; ++attempt) {
    const JointClosure closure = closeJointly(closing, rest, stiffness, turnStiffness);
    const Eigen::VectorXd& closed = closure.lengths;
    bool folded = false;
    for (std::size_t p = 0; p < patches.size(); ++p) {
      Eigen::VectorXd lengths(closing[p].edge.size());
      for (std::size_t k = 0; k < closing[p].edge.size(); ++k) lengths[k] = closed[closing[p].edge[k]];
      const Eigen::MatrixXd& tangents = closure.tangents[p];
      bool ok = closing[p].rigid || closingGap(closing[p], tangents, closed) <= kMaxClosingGap;
      closedLengths[p] = lengths;
      try {
        if (closing[p].rigid) flats[p].uv = unfoldFromLengths(patches[p]->mesh, patches[p]->boundary[0], lengths);
        else if (ok)
          flats[p] = relaxedExtension(*problems[p], patches[p]->mesh, patches[p]->boundary[0], lengths, tangents);
      } catch (const SolverFailure&) {
        ok = false;  // a length closed to <= 0, or a triangle that cannot be made
      }
      closedJointly[p] = ok;
      std::vector<Eigen::Vector2d> outline;
      if (ok)
        for (int b : patches[p]->boundary[0]) outline.push_back(flats[p].uv[b]);
      bool overBound = false;
      // A rigid piece's sliver (collinear in 3D) whose two outline edges
      // the closing shortened keeps its 3D height, and so not their
      // lengths: its seams would not match their other sides.
      if (ok && closing[p].rigid)
        overBound = largestLengthChange(flats[p].uv, patches[p]->boundary[0], lengths) > kMaxClosingGap;
      if (ok) {
        const FlatteningQuality q = measureFlattening(patches[p]->mesh, flats[p].uv);
        ok = q.flippedTriangles == 0;
        overBound |= options.maxAreaChange > 0 && q.areaChange > options.maxAreaChange;
      }
      if (!ok || overBound || !isSimplePolygon(outline)) {
        folded = true;
        for (int c : closing[p].edge) stiffness[c] *= 30.0;
        turnStiffness[static_cast<Eigen::Index>(p)] *= 30.0;
      }
    }
    if (!folded) break;
  }
  // A piece the joint closing could not close keeps its own closing (or,
  // should that fail too, its 3D lengths laid flat) and is marked, for the
  // pattern stage to cut it again.
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (closedJointly[p]) continue;
    const FlatteningProblem& problem = *problems[p];
    try {
      flats[p] = closing[p].rigid
                     ? Flattening{unfoldFromLengths(patches[p]->mesh, patches[p]->boundary[0], problem.boundaryLengths())}
                     : relaxedExtension(problem, patches[p]->mesh, patches[p]->boundary[0],
                                        closeCurve(problem.boundaryLengths(), problem.boundaryTangents()),
                                        problem.boundaryTangents());
    } catch (const SolverFailure&) {
      flats[p] = relaxedExtension(problem, patches[p]->mesh, patches[p]->boundary[0], problem.boundaryLengths(),
                                  problem.boundaryTangents());
    }
    closedLengths[p] = problem.boundaryLengths();
  }

  if (options.massSpring) {
    pattern.flattener = Flattener::MassSpring;
    for (std::size_t p = 0; p < patches.size(); ++p) {
      const Patch& patch = *patches[p];
      try {
        const MassSpringFlattening relaxed =
            flattenMassSpring(patch.mesh, patch.boundary[0], flats[p].uv, closedLengths[p]);
        std::vector<Eigen::Vector2d> outline;
        for (int b : patch.boundary[0]) outline.push_back(relaxed.uv[b]);
        if (relaxed.flippedTriangles == 0 && isSimplePolygon(outline)) {
          flats[p].uv = relaxed.uv;
          continue;
        }
      } catch (const std::exception&) {
        // InvalidInput or SolverFailure: the piece keeps its closing.
      }
      ++pattern.massSpringKept;
    }
  }

  // Pieces in millimetres.
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const Patch& patch = *patches[p];
    const Flattening& flat = flats[p];
    const FlatteningQuality q = measureFlattening(patch.mesh, flat.uv);
    const double deformation = edgeDeformationRate(patch.mesh, flat.uv);
    pattern.maxDeformationRate = std::max(pattern.maxDeformationRate, deformation);
    pattern.meanDeformationRate += deformation / static_cast<double>(patches.size());
    PatternPiece piece;
    piece.id = "P" + std::to_string(p + 1);
    piece.name = piece.id;
    // Input faces, once each: a polygon's triangles share its id, and a face
    // split by a straightened seam is in each piece that has a part of it.
    for (int f : patch.globalFace) piece.triangleFaces.push_back(mesh.sourceFace.empty() ? f : mesh.sourceFace[f]);
    piece.faces = piece.triangleFaces;
    std::sort(piece.faces.begin(), piece.faces.end());
    piece.faces.erase(std::unique(piece.faces.begin(), piece.faces.end()), piece.faces.end());
    for (int v = 0; v < patch.mesh.numVertices(); ++v) {
      const int g = patch.globalVertex[v];
      piece.vertices2d.push_back(flat.uv[v] * mmPerMeshUnit);
      piece.vertexSource.push_back(mesh.sourceVertex.empty() ? g : mesh.sourceVertex[g]);
      piece.vertices3d.push_back(in.transform.toOriginal(mesh.positions[g]) * pattern.mmPerUnit);
    }
    piece.triangles = patch.mesh.triangles;
    piece.outline = patch.boundary[0];
    piece.areaChange = q.areaChange;
    piece.flippedTriangles = q.flippedTriangles;
    piece.closedJointly = closedJointly[p];
    pattern.maxAreaChange = std::max(pattern.maxAreaChange, q.areaChange);
    pattern.pieces.push_back(std::move(piece));
  }

  // Seam sides: runs of outline edges of one segment, broken at segment ends.
  std::vector<std::vector<PatternSeamSide>> sidesOfSegment(segmentKinds.size());
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const Patch& patch = *patches[p];
    const auto& loop = patch.boundary[0];
    const int n = static_cast<int>(loop.size());
    auto segmentOf = [&](int k) {
      return edgeSegment[edgeBetween(topo, patch.globalVertex[loop[k % n]], patch.globalVertex[loop[(k + 1) % n]])];
    };
    auto breaksAt = [&](int k) {  // a side starts at outline vertex k
      return endpoint[patch.globalVertex[loop[k % n]]] || segmentOf(k) != segmentOf((k + n - 1) % n);
    };
    int start = 0;
    while (start < n && !breaksAt(start)) ++start;
    if (start == n) throw SolverFailure("a piece's outline has no seam end");
    for (int k = start; k < start + n;) {
      PatternSeamSide side;
      side.piece = static_cast<int>(p);
      side.outlineFrom = k % n;
      const int segment = segmentOf(k);
      int end = k + 1;
      while (end < start + n && !breaksAt(end)) ++end;
      side.outlineTo = end % n;
      for (int i = k; i < end; ++i)
        side.length2d += (pattern.pieces[p].vertices2d[loop[(i + 1) % n]] - pattern.pieces[p].vertices2d[loop[i % n]]).norm();
      sidesOfSegment[segment].push_back(side);
      k = end;
    }
  }
  for (std::size_t s = 0; s < sidesOfSegment.size(); ++s) {
    auto& sides = sidesOfSegment[s];
    if (sides.empty()) continue;
    PatternSeam seam;
    seam.id = "S" + std::to_string(pattern.seams.size() + 1);
    const bool dart = sides.size() == 2 && sides[0].piece == sides[1].piece;
    seam.type = seamType(segmentKinds[s], dart);
    for (int e = 0; e < topo.numEdges(); ++e)
      if (edgeSegment[e] == static_cast<int>(s))
        seam.length3d += (mesh.positions[topo.edges[e][0]] - mesh.positions[topo.edges[e][1]]).norm() * mmPerMeshUnit;
    if (sides.size() == 2) {
      const double a = sides[0].length2d, b = sides[1].length2d;
      pattern.maxSeamMismatch = std::max(pattern.maxSeamMismatch, std::abs(a - b) / std::max(a, b));
    }
    pattern.seamLengthMm += seam.length3d;
    seam.sides = std::move(sides);
    pattern.seams.push_back(std::move(seam));
  }
  if (piecesOut) *piecesOut = std::move(pieces);
  return pattern;
}

}  // namespace plush
