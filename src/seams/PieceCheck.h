// The developability test of one piece (the seed's test and ours): is it a
// disk that flattens, length-preserving, without folds, within the area
// bounds and with a simple outline?
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/TriMesh.h"
#include "seams/Pieces.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace plush {

struct SourceMesh;
struct InteriorFactor;

struct PieceVerdict {
  bool ok = false;
  std::string reason;            // "not a disk", "area change 0.081", "flipped", "outline not simple", ""
  double areaChange = 0.0;
  bool overArea = false;         // failed only on the area bounds or the closing change (what a dart eases)
  bool outlineCrosses = false;   // passed all else, but the flat outline meets itself
  std::vector<Eigen::Vector2d> crossedOutline;  // with outlineCrosses: the outline (cutPiece's boundary loop, flat)
  std::vector<int> flippedCorners;  // with "flipped triangles": the flipped triangles' mesh vertices
  std::shared_ptr<const InteriorFactor> factor;  // with keepFactor: the passing piece's factorised interior
  double width = 0.0;            // a passing piece: narrowestWidth of its flat outline
};

/// The developability test of one piece: a disk whose length-preserving
/// flattening closes with at most 1 % change of a boundary edge, flips no
/// triangle, changes the area by at most `maxAreaChange`, stretches its
/// triangles by at most `maxMeanDistortion` on average and has a simple outline.
/// A triangle keeping `minAreaRatio` of its area or less counts as flipped.
/// `source` (sourceMesh(mesh)), when given, spares computing the corner
/// angles and ordering a small piece again; `inside` (PieceVerdict::factor
/// of a piece within `faces`), ordering and factorising that piece again.
/// With `keepFactor`, a piece that passes and orders itself keeps its factor.
PieceVerdict checkPiece(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                        const std::vector<std::uint8_t>& seam, double maxAreaChange, double maxMeanDistortion,
                        double minAreaRatio = 0.0, const SourceMesh* source = nullptr,
                        const InteriorFactor* inside = nullptr, bool keepFactor = false);

/// checkPiece on every piece of `pieces`, spread over `threads`, largest
/// piece first; verdicts by piece index.
std::vector<PieceVerdict> checkPieces(const TriMesh& mesh, const MeshTopology& topo, const PieceSet& pieces,
                                      const std::vector<std::uint8_t>& seam, double maxAreaChange,
                                      double maxMeanDistortion, double minAreaRatio, int threads,
                                      const SourceMesh* source = nullptr);

}  // namespace plush
