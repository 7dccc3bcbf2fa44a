// Greedy seam removal (seed chapter 5.3): starting from the candidates, take
// segments away, worst (highest cost) first, keeping a removal only when
// every piece it touches is still a disk that flattens with area change
// <= h, no flipped triangle and a simple outline.
#pragma once

#include "seams/Pieces.h"
#include "seams/SeamGraph.h"

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace plush {

struct SourceMesh;
struct InteriorFactor;

/// The final seam smoothing lets a piece's mean area distortion go this much
/// (relative) over max_distortion, h staying as it is; a speck joining a
/// neighbour at the end of the removal is judged so too.
constexpr double kFinalDistortionSlack = 0.05;

struct SeamRemovalOptions {
  double maxAreaChange = 0.05;   // h: |A2D - A3D| / A3D of the whole piece (the seed's test)
  double maxMeanDistortion = 0.175;  // area-weighted mean |a2D / a3D - 1| over the piece's triangles
  int maxCuts = 400;             // cuts added to make the starting pieces developable
  bool pruneDarts = true;        // a removal also takes away the seam chains it leaves dangling
  bool openDarts = false;        // at the fixed point, segments that cannot go whole go in part, leaving darts
  bool cutBays = false;          // a removal whose piece's outline crosses at a bay may go with a shorter cut from the bay (seams/BayCut)
  bool rerouteTubeSeams = false; // at the end, a long seam opening a tube of its piece may move to a path between the tube's loops cheaper under W
  // At the fixed point, a segment between two pieces may go with a shorter
  // cut across their merged piece (of the order kept). On the 85 closed
  // samples summed seam length / sqrt(area) 587.2 -> 575.6, 459 -> 442
  // pieces, 18 shorter and none longer; 0.25 s more for the teddy.
  bool moveSeams = true;
  double timeLimitSeconds = 30;  // the removal stops here (every piece is still developable then)
  const std::atomic<bool>* stop = nullptr;  // set from another thread: stop as at the time limit (a Cancel)
  int threads = 2;               // piece checks run ahead on this many threads (same result for any count)
  // The greedy removal takes segments worst first, by mean W times length to
  // the power p, and runs once per p given here, side by side on the
  // threads; the result with the shortest seams is kept. The greedy ends in
  // one of many fixed points, and which depends on the order: on the 85
  // closed samples, p = 1.5 alone gave seam length / sqrt(area) summed to
  // 597.2 with 471 pieces (81 under 12), p = 3 alone 598.0 and 532 (81),
  // the shorter of the two 585.8 and 460 (82).
  std::vector<double> lengthExponents = {1.5, 3.0};
  // On meshes with more triangles only the first order runs: there the
  // removal alone keeps both threads busy, so a second one costs as much
  // again (bunny00, 75k triangles: 11.2 s to 18.7 s, seams unchanged),
  // where on the teddy (28k) it costs 0.3 s.
  int moreOrdersUpToTriangles = 40000;
  // A removal that leaves a piece wider than this (narrowestWidth of its flat
  // outline, mesh units) is refused: the fabric's room across at the sheets'
  // size (fabricRoomAcross), so the pieces fit on the fabric.
  double maxPieceWidth = std::numeric_limits<double>::infinity();
  // Segments with any of these kinds are never removed: texture seams and
  // the user's locks always; part boundaries too when the user wants the
  // parts kept as pieces.
  std::uint8_t keptKinds = kTexture | kLocked | kTemplate;
};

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
/// distortion), added as a cut (kCut). The first path alone cut the
/// couplingdown's piece at area change 0.0505 into two that crossed
/// themselves, one at 0.0965. False, and nothing added, when none passes or
/// the piece is not a disk with one boundary loop.
bool addCutThroughWherePartsPass(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                 const std::vector<int>& faces, double maxAreaChange,
                                 std::vector<std::uint8_t>& edgeKinds, int threads = 1);

/// Adds a cut (kCut) from mesh vertex `a` to `b`, both on the boundary of
/// the piece made of `faces`, along the shortest path of edges inside the
/// piece, so the piece falls apart there. Returns false when there is no
/// such path.
bool addCutBetween(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces, int a, int b,
                   std::vector<std::uint8_t>& edgeKinds);

struct SeamRemovalStats {
  int cutsAdded = 0;
  int segmentsTried = 0;
  int segmentsRemoved = 0;
  int passes = 0;
  int pieceChecks = 0;
  int dartsOpened = 0;           // segments taken away in part, the rest left as a dart
  int baysCut = 0;               // segments taken away with a shorter cut from the bay their piece's outline crossed at
  int crumbsAbsorbed = 0;        // tiny pieces merged into a neighbour at the end, leaving darts
  int seamsRerouted = 0;         // seams that opened a tube moved to a cheaper path between its ends' loops
  int seamsMoved = 0;            // segments between two pieces taken away with a shorter cut across the merged piece
  bool timedOut = false;         // stopped by timeLimitSeconds before the fixed point
  double lengthExponent = 1.5;   // of the removal order kept (SeamRemovalOptions::lengthExponents)
  int ordersTried = 1;
  // The width bound (SeamRemovalOptions::maxPieceWidth): pieces it refused,
  // and the widest piece that passed. No refusal and a bound at least that
  // wide give the same removal.
  int widthRefusals = 0;
  double widestPassing = 0.0;
};

/// Runs makePiecesDevelopable, then the greedy removal to a fixed point
/// (once per options.lengthExponents, keeping the shortest seams; then, with
/// options.moveSeams, seams moved to shorter cuts and more passes);
/// then, with options.rerouteTubeSeams, a long seam that opens a tube of its
/// piece moves to a path between the tube's loops that costs less under W,
/// where the piece still passes.
/// Segments with kinds in options.keptKinds (texture seams) are never
/// removed. `nodes`: vertices that always end
/// segments (the extreme points). Deterministic.
SeamRemovalStats removeSeamsGreedily(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
                                     const std::vector<int>& nodes, std::vector<std::uint8_t>& edgeKinds,
                                     const SeamRemovalOptions& options = {});

}  // namespace plush
