#include "pattern/MirrorPattern.h"

#include <algorithm>
#include <map>

namespace plush {
namespace {

Eigen::Vector2d flipped(const Eigen::Vector2d& p) { return {-p.x(), p.y()}; }

// Outline position k of a piece of n outline vertices, in its image (whose
// outline runs the other way round from the same first vertex).
int imageIndex(int k, int n) { return (n - k) % n; }

PatternPiece imageOf(const PatternPiece& piece, const MirrorSymmetry& symmetry, const MirrorPlane& planeMm) {
  PatternPiece image = piece;
  image.mirrorOf = piece.id;
  for (int& f : image.triangleFaces) f = symmetry.mirrorFace(f);
  for (int& f : image.faces) f = symmetry.mirrorFace(f);
  std::sort(image.faces.begin(), image.faces.end());
  for (int& v : image.vertexSource) v = symmetry.mirrorVertex(v);
  for (Eigen::Vector3d& p : image.vertices3d) p = planeMm.mirrored(p);
  for (Eigen::Vector2d& p : image.vertices2d) p = flipped(p);
  for (auto& t : image.triangles) std::swap(t[1], t[2]);
  const int n = static_cast<int>(piece.outline.size());
  for (int k = 0; k < n; ++k) image.outline[imageIndex(k, n)] = piece.outline[k];
  image.cutOutline.clear();
  image.placement = {};
  image.printPlacement = {};
  image.grain = flipped(piece.grain);
  image.labelAt = flipped(piece.labelAt);
  return image;
}

// The side of `piece`'s image that runs along the same points as `side`.
PatternSeamSide imageOf(const PatternSeamSide& side, int imagePiece, int outlineSize) {
  PatternSeamSide image = side;
  image.piece = imagePiece;
  image.outlineFrom = imageIndex(side.outlineTo, outlineSize);
  image.outlineTo = imageIndex(side.outlineFrom, outlineSize);
  image.reversed = !side.reversed;
  image.notches.clear();
  image.labelAt = flipped(side.labelAt);
  return image;
}

}  // namespace

std::optional<MirroredPieces> mirrorPattern(const Pattern& pattern, const MirroredSeamMesh& mirrored,
                                            const std::vector<int>& facePiece, const std::vector<std::uint8_t>& kinds,
                                            const MirrorSymmetry& symmetry, const NormalizeTransform& transform,
                                            std::string* whyNot) {
  auto refuse = [&](const std::string& why) -> std::optional<MirroredPieces> {
    if (whyNot) *whyNot = why;
    return std::nullopt;
  };
  const int pieces = static_cast<int>(pattern.pieces.size());
  // Per piece: in the half (1), in the other (0); a piece in both refuses.
  std::vector<int> inHalf(pieces, -1);
  for (int p = 0; p < pieces; ++p)
    for (int f : pattern.pieces[p].triangleFaces) {
      const int mine = symmetry.inHalf(f) ? 1 : 0;
      if (inHalf[p] >= 0 && inHalf[p] != mine)
        return refuse("piece " + pattern.pieces[p].id + " lies on both sides of the mirror plane");
      inHalf[p] = mine;
    }
  MirroredPieces out;
  out.pattern = pattern;
  out.pattern.pieces.clear();
  out.pattern.seams.clear();
  const MirrorPlane planeMm{transform.toOriginal(symmetry.plane.point) * pattern.mmPerUnit, symmetry.plane.normal, 0.0};
  std::vector<int> kept(pieces, -1);  // the half's pieces: their index in the result (the image's is one more)
  for (int p = 0; p < pieces; ++p) {
    if (inHalf[p] != 1) continue;
    kept[p] = static_cast<int>(out.pattern.pieces.size());
    out.pattern.pieces.push_back(pattern.pieces[p]);
    out.pattern.pieces.push_back(imageOf(pattern.pieces[p], symmetry, planeMm));
  }
  out.pattern.maxAreaChange = 0;
  for (std::size_t i = 0; i < out.pattern.pieces.size(); ++i) {
    PatternPiece& piece = out.pattern.pieces[i];
    out.pattern.maxAreaChange = std::max(out.pattern.maxAreaChange, piece.areaChange);
    piece.id = piece.name = "P" + std::to_string(i + 1);
    if (i % 2 == 1) piece.mirrorOf = out.pattern.pieces[i - 1].id;
  }

  out.pattern.seamLengthMm = 0;
  out.pattern.maxSeamMismatch = 0;
  auto add = [&](PatternSeam seam) {
    seam.id = "S" + std::to_string(out.pattern.seams.size() + 1);
    out.pattern.seamLengthMm += seam.length3d;
    if (seam.sides.size() == 2) {
      const double a = seam.sides[0].length2d, b = seam.sides[1].length2d;
      out.pattern.maxSeamMismatch = std::max(out.pattern.maxSeamMismatch, std::abs(a - b) / std::max(a, b));
    }
    out.pattern.seams.push_back(std::move(seam));
  };
  for (const PatternSeam& seam : pattern.seams) {
    PatternSeam own = seam, image = seam;
    own.sides.clear();
    image.sides.clear();
    bool other = false;  // a side on the other half's pieces
    for (const PatternSeamSide& side : seam.sides) {
      if (kept[side.piece] < 0) {
        other = true;
        continue;
      }
      PatternSeamSide mine = side;
      mine.piece = kept[side.piece];
      mine.notches.clear();
      const int n = static_cast<int>(pattern.pieces[side.piece].outline.size());
      own.sides.push_back(mine);
      image.sides.push_back(imageOf(side, mine.piece + 1, n));
    }
    if (own.sides.empty()) continue;
    if (other) {
      // Between the halves: the piece's side sewn to its image's.
      if (own.sides.size() != 1)
        return refuse("seam " + seam.id + " between the halves has " + std::to_string(own.sides.size()) +
                      " sides in one");
      own.sides.push_back(image.sides.front());
      add(std::move(own));
      continue;
    }
    add(std::move(own));
    add(std::move(image));
  }

  // Per triangle and per edge of the mirrored mesh, as the pieces now are.
  const int half = mirrored.halfTriangles;
  out.facePiece.assign(facePiece.size(), -1);
  for (int t = 0; t < half; ++t) {
    const int p = kept[facePiece[t]];
    if (p < 0) return refuse("a triangle of the half is in a piece of the other");
    out.facePiece[t] = p;
    out.facePiece[t + half] = p + 1;
  }
  out.kinds = kinds;
  const MeshTopology& topo = mirrored.seams.topo;
  for (int e = 0; e < topo.numEdges(); ++e) {
    const int image = mirrored.mirrorEdge[e];
    // The half's edges: those whose faces are the half's triangles.
    bool mine = true;
    for (int f : topo.edgeFaces[e]) mine &= f < half;
    if (mine && image != e) out.kinds[image] = kinds[e];
  }
  return out;
}

void remirrorTwins(Pattern& pattern) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < pattern.pieces.size(); ++i) index[pattern.pieces[i].id] = i;
  for (PatternPiece& twin : pattern.pieces) {
    const auto it = twin.mirrorOf.empty() ? index.end() : index.find(twin.mirrorOf);
    if (it == index.end()) continue;
    const PatternPiece& piece = pattern.pieces[it->second];
    bool made = piece.triangles.size() == twin.triangles.size() && piece.vertices2d.size() == twin.vertices2d.size();
    for (std::size_t t = 0; made && t < piece.triangles.size(); ++t) {
      const auto& a = piece.triangles[t];
      made = twin.triangles[t] == std::array<int, 3>{a[0], a[2], a[1]};
    }
    if (!made) continue;
    for (std::size_t v = 0; v < piece.vertices2d.size(); ++v) twin.vertices2d[v] = flipped(piece.vertices2d[v]);
    twin.stuffingShrink = piece.stuffingShrink;
    twin.areaChange = piece.areaChange;
    twin.flippedTriangles = piece.flippedTriangles;
  }
}

}  // namespace plush
