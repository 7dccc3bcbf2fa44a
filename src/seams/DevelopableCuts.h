// Cuts that make pieces developable: the cuts the removal starts from
// (makePiecesDevelopable), and one cut through a piece, chosen several ways.
#pragma once

#include "mesh/MeshTopology.h"
#include "mesh/TriMesh.h"
#include "seams/SeamRemovalOptions.h"

#include <cstdint>
#include <vector>

namespace plush {

struct SourceMesh;

/// Adds cut seams (kCut) until every piece passes checkPiece: closed pieces
/// get a loop through two far vertices, pieces with several boundary loops a
/// path joining two loops, others a balanced path across them between
/// opposite boundary vertices (see addCutThrough; or through their most
/// curved vertex). Paths follow the seam cost `w`; a piece no path can cut
/// is cut into its triangles.
/// Returns the cuts added. `source`: sourceMesh(mesh), made here if not given.
int makePiecesDevelopable(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                          std::vector<std::uint8_t>& edgeKinds, const SeamRemovalOptions& options,
                          const SourceMesh* source = nullptr);

/// Adds one cut (kCut) through the piece made of `faces`, or with
/// `intoTriangles` cuts it into its triangles (always developable). A disk
/// is cut across, between boundary vertices half-way round its outline,
/// along the cheapest path under `w`: the first such path found, or with
/// `balanced` (as makePiecesDevelopable does) the one of 8 tried whose
/// smaller part is largest per cost (the 8 found on `threads`). The first
/// path often ran beside the outline and trimmed a sliver. Returns false
/// when nothing could be cut.
bool addCutThrough(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                   const std::vector<int>& faces, std::vector<std::uint8_t>& edgeKinds,
                   bool intoTriangles = false, bool balanced = false, int threads = 1);

/// Whether each part the piece made of `faces` falls into with `cut` added
/// to its seams `edgeKinds` passes checkPiece under `maxAreaChange`, with
/// any mean distortion (what a recut must give after the last flattening).
bool partsLieFlat(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                  const std::vector<std::uint8_t>& edgeKinds, const std::vector<int>& cut, double maxAreaChange);

/// For a piece the last flattening refused: of the 8 paths across it that
/// addCutThrough's balanced choice tries, the first (in order round its
/// outline) whose parts each pass checkPiece under `maxAreaChange` (any mean
/// distortion), added as a cut (kCut). The first path alone can cut a piece
/// just over h into two whose outlines cross themselves, one far over h.
/// False, and nothing added, when none passes or the piece is not a disk
/// with one boundary loop.
bool addCutThroughWherePartsPass(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                 const std::vector<int>& faces, double maxAreaChange,
                                 std::vector<std::uint8_t>& edgeKinds, int threads = 1);

/// Adds a cut (kCut) from mesh vertex `a` to `b`, both on the boundary of
/// the piece made of `faces`, along the shortest path of edges inside the
/// piece, so the piece falls apart there. Returns false when there is no
/// such path.
bool addCutBetween(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces, int a, int b,
                   std::vector<std::uint8_t>& edgeKinds);

}  // namespace plush
