// Mirror pattern: a pattern cut from mirrored seams made exactly
// symmetric, every piece of the half beside its mirror image, so that the
// two are one drawing cut twice ("cut 2, one reversed") and every seam
// side meets its partner to the last digit.
#pragma once

#include "mesh/Normalize.h"
#include "pattern/Pattern.h"
#include "seams/MirroredSeams.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace plush {

struct MirroredPieces {
  Pattern pattern;
  std::vector<int> facePiece;          // per triangle of the mirrored seams' mesh
  std::vector<std::uint8_t> kinds;     // per edge of it: the half's seams and their images
};

/// `pattern` as assembled from `mirrored.seams` (with `kinds` its final
/// seams, recuts included, and `facePiece` its pieces per triangle),
/// `symmetry` the surface's its faces and vertices refer to, `transform`
/// from that surface's input coordinates. The half's pieces are kept, in
/// their order, each followed by its mirror image (mirrorOf set), in place
/// of the other half's pieces; seams likewise, a seam between the halves
/// sewing a piece to its own image. None, with `whyNot` said, when a piece
/// lies in both halves.
std::optional<MirroredPieces> mirrorPattern(const Pattern& pattern, const MirroredSeamMesh& mirrored,
                                            const std::vector<int>& facePiece, const std::vector<std::uint8_t>& kinds,
                                            const MirrorSymmetry& symmetry, const NormalizeTransform& transform,
                                            std::string* whyNot = nullptr);

/// Makes every twin that mirrorPattern made (mirrorOf set, the same
/// triangles turned) the mirror image of its piece again after the pieces
/// changed (compensated for stuffing), so that the pair stays one drawing.
void remirrorTwins(Pattern& pattern);

}  // namespace plush
