#include "pattern/MakePattern.h"

#include "flatten/OverlapCheck.h"
#include "fields/MirrorPlane.h"
#include "mesh/Errors.h"
#include "parts/EditPart.h"
#include "parts/LearnedParts.h"
#include "parts/PartSides.h"
#include "parts/RefineSegmentation.h"
#include "pattern/MergeNarrowPieces.h"
#include "pattern/MirrorPattern.h"
#include "pattern/NarrowPieces.h"
#include "seams/ApplySeamEdits.h"
#include "seams/BayCut.h"
#include "seams/CentreSeams.h"
#include "seams/ClosedSlit.h"
#include "seams/Pieces.h"
#include "seams/SeamCandidates.h"
#include "seams/SeamGraph.h"
#include "seams/RemovalOnTautSeams.h"
#include "seams/SegmentationParts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <set>

namespace plush {
namespace {
constexpr int kMaxRecutRounds = 5;
// Joins of pieces too narrow to sew to a neighbour: each flattens the whole
// pattern again, so as many as make this many faces flattened, 4 to 40 (40
// on the teddy's 28,000 triangles; the template method's triceratops needs
// 20 or so).
constexpr long long kNarrowJoinFaces = 1'200'000;
constexpr int kMinNarrowJoins = 4, kMaxNarrowJoins = 40;
// Up to this round, the triangles of a piece that fell into them are joined
// again by the greedy removal; after it, they stay (and always pass).
constexpr int kMaxRejoinRound = 2 * kMaxRecutRounds;
// A seam may come out this much longer or shorter than on the toy before the
// piece is cut again: as much as a piece's area may change (h; the removal
// allows 1 % when a piece closes alone). At 3 %, two small pieces of the man
// with one seam at 3.03 % were cut again for 5 rounds, into 48 pieces instead
// of 26; on the 77 closed samples the most a shipped seam edge now comes out
// off is 3.1 % (4 of 76,690 outline edges over 3 %).
constexpr double kMaxStretch = 0.05;

// The removal keeps pieces this much narrower than the fabric's room: the
// joint closing moves each a little from the flattening the removal judged.
constexpr double kFabricRoomMargin = 0.97;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Centre seams are structural seams the removal keeps (as a lock).
std::vector<std::uint8_t> withCentreSeams(std::vector<std::uint8_t> kinds, const std::vector<int>& centreEdges) {
  for (int e : centreEdges) kinds[e] |= kStructural | kLocked;
  return kinds;
}
}  // namespace

CandidateStage findSeamCandidates(const PatternRequest& r) {
  const TriMesh& mesh = *r.mesh;
  const MeshTopology topo = buildTopology(mesh);
  CandidateStage out;
  auto t = Clock::now();
  std::vector<int> facePart;
  const bool byTemplate = r.method == SeamMethod::Template;
  if (byTemplate && !r.templates) throw InvalidInput("the template method needs a template library");
  if (static_cast<int>(r.facePart.size()) == mesh.numTriangles()) {
    facePart = r.facePart;
  } else if (byTemplate) {
    facePart = modelParts(mesh, r.segmenter).facePart;
  } else if ((r.segmentation || r.method == SeamMethod::Parts) && r.segmenter == Segmenter::Learned) {
    LearnedPartsOptions options;
    options.refine = r.refineParts;
    facePart = segmentLearned(mesh, topo, shippedSegmenter(), options).facePart;
  } else if (r.segmentation || r.method == SeamMethod::Parts) {
    SegmentationOptions options;
    options.clusters = r.segmentationClusters;
    options.smoothing = r.segmentationSmoothing;
    options.threads = r.threads;
    facePart = segmentParts(mesh, options).facePart;
    if (r.refineParts) facePart = refineParts(mesh, topo, facePart);
  }
  out.seconds["segmentation"] = secondsSince(t);
  out.facePart = facePart;

  // The sides' boundaries are part boundaries to the candidates; the
  // stage's parts stay the segmentation's.
  std::vector<int> candidateParts = facePart;
  if (r.method == SeamMethod::Parts && r.partSides && !facePart.empty()) {
    t = Clock::now();
    candidateParts = splitPartSides(mesh, topo, facePart, r.symmetry ? &r.symmetry->plane : nullptr).faceSide;
    out.seconds["part_sides"] = secondsSince(t);
  }

  t = Clock::now();
  SeamCandidateInput candidates;
  candidates.mesh = &mesh;
  candidates.topo = &topo;
  candidates.w = r.w;
  if (r.structuralSeams && !byTemplate) candidates.extremePoints = r.extremePoints;
  candidates.facePart = std::move(candidateParts);
  candidates.threads = r.threads;
  std::vector<std::uint8_t> kinds = buildSeamCandidates(candidates).edgeKinds;
  out.seconds["seam_candidates"] = secondsSince(t);
  if (byTemplate) {
    t = Clock::now();
    TemplateSeamOptions options;
    options.choices = r.templateChoices;
    TemplateSeamResult designed = templateSeams(mesh, topo, facePart, *r.templates, options);
    for (std::size_t e = 0; e < kinds.size(); ++e) kinds[e] |= designed.edgeKinds[e];
    out.templateParts = std::move(designed.parts);
    for (const PartTemplate& part : out.templateParts) {
      Pattern::TemplateUse use;
      use.part = part.part;
      use.note = part.note;
      if (part.chosen >= 0) use.chosen = r.templates->templates[part.chosen].name;
      for (const TemplateMatch& m : part.best)
        use.best.push_back({r.templates->templates[m.index].name, {m.shape, m.structure}});
      out.templateUses.push_back(std::move(use));
    }
    out.seconds["template_seams"] = secondsSince(t);
  }
  out.method = r.method;

  // Shortest paths zig-zag along the mesh edges. The candidates are pulled
  // taut on the surface and the mesh refined along them before the removal,
  // so the removal judges the pieces as they will be cut (a jagged outline
  // flattens more easily than a smooth one).
  t = Clock::now();
  out.seams = r.smoothSeams ? smoothSeams(mesh, topo, kinds, r.w, r.extremePoints)
                            : seamsOnEdges(mesh, topo, kinds, r.w, r.extremePoints);
  out.zigZagRatio = out.seams.lengthTaut > 0 ? out.seams.lengthOnEdges / out.seams.lengthTaut : 1.0;
  out.seconds["seam_smoothing"] = secondsSince(t);
  return out;
}

RemovalStage removeSeams(const SmoothedSeamMesh& candidates, const PatternRequest& r, const RemovalStage* previous) {
  RemovalStage out;
  auto t = Clock::now();
  const SmoothedSeamMesh& c = candidates;
  SeamRemovalOptions removal = r.removal;  // the template method keeps its parts' boundaries
  if (r.method == SeamMethod::Template) removal.keptKinds |= kSegmentation | kTemplate;
  if (r.method == SeamMethod::Parts) removal.keptKinds |= kSegmentation;
  removal.maxPieceWidth = pieceWidthBound(c.mesh, r.sheets);
  if (previous && previous->unedited.size() == c.kinds.size()) {
    out.unedited = previous->unedited;
    out.uneditedStats = previous->uneditedStats;
    out.centreEdges = previous->centreEdges;
    out.centreSeamShare = previous->centreSeamShare;
    out.mirrorPlanes = previous->mirrorPlanes;
  } else {
    if (r.symmetry) {
      out.centreEdges = edgesBetweenHalves(c.mesh, c.topo, *r.symmetry);
      out.mirrorPlanes = 1;
    } else if (const std::optional<MirrorPlane> plane = centreSeamPlane(c.mesh, r.centreSeams, &out.mirrorPlanes)) {
      out.centreEdges = centreSeamEdges(c.mesh, c.topo, c.w, *plane);
    }
    out.unedited = withCentreSeams(c.kinds, out.centreEdges);
    out.uneditedStats = removeSeamsGreedily(c.mesh, c.topo, c.w, r.extremePoints, out.unedited, removal);
    if (!out.centreEdges.empty()) {
      const std::vector<double> lengths = edgeLengths(c.mesh, c.topo);
      const double all = seamLength(lengths, out.unedited);
      double centreLength = 0;
      for (int e : out.centreEdges) centreLength += lengths[e];
      out.centreSeamShare = all > 0 ? centreLength / all : 0.0;
    }
  }
  std::vector<std::uint8_t> kept = out.unedited;
  std::vector<double> editedW;  // with edits: the seam cost the edited removal cut under
  out.stats = out.uneditedStats;
  if (!r.seamEdits.empty()) {
    // The edits mean seams as the unedited removal leaves them (what the
    // user saw and clicked); the removal runs again from the edited start.
    // The edited removal starts from the same candidates, centre seams and all.
    SeamEditPlan plan = planSeamEdits(c.mesh, c.topo, c.w, r.extremePoints, withCentreSeams(c.kinds, out.centreEdges),
                                      out.unedited, r.seamEdits, removal.keptKinds);
    kept = plan.kinds;
    out.stats = removeSeamsGreedily(c.mesh, c.topo, plan.w, r.extremePoints, kept, removal);
    judgeSeamRemovals(c.mesh, c.topo, out.unedited, kept, removal, plan);
    out.edits = std::move(plan.outcomes);
    editedW = std::move(plan.w);
  }
  out.seconds["seam_removal"] = secondsSince(t);

  // What the removal kept (and the cuts it added) is pulled taut once more:
  // the segments are longer now, joined where removed seams met them.
  // Pieces that no longer pass keep their seams on the edges.
  t = Clock::now();
  SmoothSeamsOptions smoothing;
  smoothing.verifyPieces = true;
  smoothing.maxAreaChange = removal.maxAreaChange;
  // The removal takes pieces up to the bound, and the mean distortion moves
  // with any change of the outline (the teddy's pieces at 0.100 come out at
  // 0.101-0.105 with their seams pulled taut): without some slack every seam
  // went back to its staircase of mesh edges.
  smoothing.maxMeanDistortion = removal.maxMeanDistortion * (1.0 + kFinalDistortionSlack);
  smoothing.threads = r.threads;
  // Centre seams between the halves of a symmetric mesh lie on the plane,
  // each the mirror of itself; pulled taut they would leave it.
  if (r.symmetry) smoothing.keptOnEdges = out.centreEdges;
  out.seams = r.smoothSeams ? smoothSeams(candidates.mesh, candidates.topo, kept, candidates.w, r.extremePoints, smoothing)
                            : seamsOnEdges(candidates.mesh, candidates.topo, kept, candidates.w, r.extremePoints);
  out.seconds["final_seam_smoothing"] = secondsSince(t);
  // With edits it runs from the edited removal's seams, under the edited
  // cost (cuts keep off removed seams); locks and restores are locked seams
  // and stay. The edits themselves mean seams of the first removal on the
  // candidates' mesh (`unedited`): the second's lie on another mesh.
  if (r.smoothSeams && r.secondRemoval) {
    t = Clock::now();
    out.second = removeAgainOnTautSeams(c.mesh, c.topo, editedW.empty() ? c.w : editedW, kept, out.seams,
                                        r.extremePoints, removal, smoothing);
    if (out.second.taken) out.seams = std::move(out.second.seams);
    out.second.seams = {};
    if (out.second.tried) out.seconds["second_removal"] = secondsSince(t);
  }
  out.zigZagRatio = out.seams.lengthTaut > 0 ? out.seams.lengthShipped / out.seams.lengthTaut : 1.0;
  return out;
}

namespace {

// Cuts the piece made of `faces` where its flat outline first meets itself
// (`crossing`): between the nearest corners of the two edges that meet,
// straight through the piece, which mostly parts a neck or a lobe laid
// over its neighbour. False when there is no such cut.
bool cutAtCrossing(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& faces,
                   const OutlineCrossing& crossing, std::vector<std::uint8_t>& kinds) {
  const Patch& patch = crossing.patch;
  const std::vector<int>& loop = patch.boundary[0];
  const int n = static_cast<int>(loop.size());
  int a = -1, b = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int i : {crossing.first, (crossing.first + 1) % n})
    for (int j : {crossing.second, (crossing.second + 1) % n}) {
      const int u = patch.globalVertex[loop[i]], v = patch.globalVertex[loop[j]];
      const double d = (mesh.positions[u] - mesh.positions[v]).norm();
      if (u != v && d < nearest) nearest = d, a = u, b = v;
    }
  return a >= 0 && addCutBetween(mesh, topo, faces, a, b, kinds);
}

// Cuts the piece made of `faces` from the bay where its flat outline
// `outline` crosses itself (bayCut), when each part then lies flat on its
// own under h (this stage's bounds: no mean-distortion bound). Without that
// check the cut parts of pinion_small's pieces failed again, round after
// round, down to 54 pieces. False when there is no such cut.
bool cutAtBay(const TriMesh& mesh, const MeshTopology& topo, const std::vector<double>& w,
              const std::vector<int>& faces, const std::vector<Eigen::Vector2d>& outline, double maxAreaChange,
              std::vector<std::uint8_t>& kinds) {
  const std::vector<int> cut = bayCut(mesh, topo, w, faces, kinds, outline);
  if (cut.empty()) return false;
  if (!partsLieFlat(mesh, topo, faces, kinds, cut, maxAreaChange)) return false;
  for (int e : cut) kinds[e] |= kCut;
  return true;
}

// The triangles of pieces that fell into them (`fallen`) are joined again as
// the greedy removal joins pieces, with every other seam held: cuts across
// such a piece can leave a part more curved than the whole (the man with
// bay cuts: a piece at area change 0.050, cut across, left one at 0.089,
// trimmed a little per round), and 2156 triangles are no pattern (its
// neighbour fell too: 7392 pieces, which libnest2d did not nest in 500 s).
void rejoinTriangles(const SmoothedSeamMesh& seams, const PatternRequest& r, const std::vector<int>& fallen,
                     std::vector<std::uint8_t>& kinds) {
  std::vector<char> inFallen(seams.mesh.numTriangles(), 0);
  for (int f : fallen) inFallen[f] = 1;
  std::vector<int> held;
  for (int e = 0; e < seams.topo.numEdges(); ++e) {
    if (!kinds[e] || (kinds[e] & kLocked)) continue;
    bool inside = seams.topo.edgeFaces[e].size() == 2;
    for (int f : seams.topo.edgeFaces[e]) inside &= inFallen[f] != 0;
    if (!inside) kinds[e] |= kLocked, held.push_back(e);
  }
  SeamRemovalOptions options = r.removal;
  options.keptKinds |= kLocked;
  options.maxPieceWidth = pieceWidthBound(seams.mesh, r.sheets);
  removeSeamsGreedily(seams.mesh, seams.topo, seams.w, r.extremePoints, kinds, options);
  for (int e : held) kinds[e] &= static_cast<std::uint8_t>(~kLocked);
}

}  // namespace

double pieceWidthBound(const TriMesh& mesh, const LayoutOptions& sheets) {
  return kFabricRoomMargin * fabricRoomAcross(mesh.positions, sheets);
}

bool removalDependsOnSheets(const RemovalStage& stage, const LayoutOptions& sheets) {
  const double bound = pieceWidthBound(stage.seams.mesh, sheets);
  for (const SeamRemovalStats* s : {&stage.uneditedStats, &stage.stats, &stage.second.stats})
    if (s->widthRefusals > 0 || s->widestPassing > bound) return true;
  return false;
}

bool flatteningDependsOnSheets(const FlattenStage& stage, const LayoutOptions& sheets) {
  if (stage.cutToFitFabric > 0) return true;
  std::vector<Eigen::Vector3d> points;  // the toy, from its pieces
  for (const PatternPiece& piece : stage.pattern.pieces)
    points.insert(points.end(), piece.vertices3d.begin(), piece.vertices3d.end());
  if (!std::isfinite(fabricRoomAcross(points, sheets))) return false;  // no cut to fit: refused at the layout
  const double scale = layoutScale(stage.pattern, sheets);
  for (const PatternPiece& piece : stage.pattern.pieces)
    if (!fitsAcrossFabric(piece, scale, sheets)) return true;
  return false;
}

FlattenStage flattenPieces(const SmoothedSeamMesh& removed, const PatternRequest& r) {
  const auto t = Clock::now();
  FlattenStage out;
  if (r.symmetry) out.mirrored = mirrorSeams(removed, *r.symmetry, &out.symmetryRefusal);
  const SmoothedSeamMesh& seams = flattenedSeams(out, removed);
  PatternInput assembly;
  assembly.mesh = &seams.mesh;
  assembly.topo = &seams.topo;
  assembly.transform = r.transform;
  assembly.edgeKinds = seams.kinds;
  assembly.w = seams.w;
  assembly.nodes = r.extremePoints;
  assembly.meshName = r.meshName;
  assembly.inputVertices = r.inputVertices;
  assembly.inputFaces = r.inputFaces;
  // The joint closing moves each piece a little from the flattening the
  // removal accepted; a piece that comes out folded or over h gets stiffer
  // seam edges in the closing first (assemblePattern). One still folded,
  // self-touching or over h gets a seam back (a cut through it) and the
  // pattern is assembled again.
  PatternOptions assemblyOptions = r.layout;
  assemblyOptions.maxAreaChange = r.removal.maxAreaChange;
  // A piece too wide for a fabric that takes the toy across (the removal
  // keeps pieces narrower, but the closing moves them a little) is cut
  // like a failing one.
  const bool cutsToFit = std::isfinite(fabricRoomAcross(seams.mesh.positions, r.sheets));
  // Assembles the pattern, cuts again what fails, until every piece passes.
  auto flattenUntilAllPass = [&]() -> PieceSet {
    for (int round = 0;; ++round) {
      PieceSet pieces;
      out.pattern = assemblePattern(assembly, assemblyOptions, &pieces);
      bool recut = false;
      std::vector<int> fallen;  // faces of the pieces cut into their triangles
      const double sheetScale = layoutScale(out.pattern, r.sheets);
      for (std::size_t p = 0; p < out.pattern.pieces.size(); ++p) {
        const PatternPiece& piece = out.pattern.pieces[p];
        std::vector<Eigen::Vector2d> outline;
        double stretch = 0.0;  // largest relative change of an outline edge from 3D
        for (std::size_t k = 0; k < piece.outline.size(); ++k) {
          const int a = piece.outline[k], b = piece.outline[(k + 1) % piece.outline.size()];
          outline.push_back(piece.vertices2d[a]);
          const double l3 = (piece.vertices3d[b] - piece.vertices3d[a]).norm();
          if (l3 > 0)
            stretch = std::max(stretch, std::abs((piece.vertices2d[b] - piece.vertices2d[a]).norm() - l3) / l3);
        }
        const bool simple = isSimplePolygon(outline);
        if (piece.closedJointly && piece.flippedTriangles == 0 && piece.areaChange <= r.removal.maxAreaChange &&
            stretch <= kMaxStretch && simple) {
          if (!cutsToFit || fitsAcrossFabric(piece, sheetScale, r.sheets)) continue;
          ++out.cutToFitFabric;
        }
        // The steps below that take seams away (a bay cut takes the seams it
        // replaces; a slit is sewn up) run only in the rounds before pieces
        // fall into triangles, so the rounds end: with bay cuts, a 65-face
        // piece of mpi_triang lost a face to the cut at its crossing and got
        // it back with a sewn-up slit in the next round, without end.
        const bool mayTakeSeams = round < kMaxRecutRounds;
        // With bay cuts, an outline crossing itself at a bay is cut from the
        // bay, where its parts pass.
        if (!simple && r.removal.cutBays && mayTakeSeams &&
            cutAtBay(seams.mesh, seams.topo, seams.w, pieces.faces[p], outline, r.removal.maxAreaChange,
                     assembly.edgeKinds)) {
          recut = true;
          continue;
        }
        // Where the outline meets itself (found once, for both steps below;
        // the bay cut leaves the seams as they were when it does not cut).
        const std::optional<OutlineCrossing> crossing =
            simple ? std::nullopt
                   : findOutlineCrossing(seams.mesh, seams.topo, pieces.faces[p], assembly.edgeKinds, outline);
        // A slit lying closed is sewn up (seams/ClosedSlit.h).
        if (crossing && mayTakeSeams &&
            sewUpClosedSlit(seams.mesh, seams.topo, pieces.faces[p], *crossing, r.removal.maxAreaChange,
                            r.removal.keptKinds, assembly.edgeKinds)) {
          recut = true;
          continue;
        }
        // A piece whose outline meets itself is cut where it does, in any
        // round (only from the last one on, pinion_small's piece was cut
        // across and trimmed a sliver per round for 5 rounds: 17 pieces /
        // 14.36; now 10 / 12.83). Any other is cut across, and from the last
        // round on falls into its triangles (which always pass), which the
        // removal joins again (rejoinTriangles), until no piece fails; a
        // piece's neighbours can change after the closing is solved again.
        if (crossing && cutAtCrossing(seams.mesh, seams.topo, pieces.faces[p], *crossing, assembly.edgeKinds)) {
          recut = true;
          continue;
        }
        const bool intoTriangles = round >= kMaxRecutRounds;
        if (intoTriangles) fallen.insert(fallen.end(), pieces.faces[p].begin(), pieces.faces[p].end());
        if (!intoTriangles && addCutThroughWherePartsPass(seams.mesh, seams.topo, seams.w, pieces.faces[p],
                                                          r.removal.maxAreaChange, assembly.edgeKinds, r.threads)) {
          recut = true;
          continue;
        }
        recut |= addCutThrough(seams.mesh, seams.topo, seams.w, pieces.faces[p], assembly.edgeKinds, intoTriangles);
      }
      if (!fallen.empty() && round < kMaxRejoinRound) rejoinTriangles(seams, r, fallen, assembly.edgeKinds);
      if (!recut) {
        for (std::size_t p = 0; p < out.pattern.pieces.size(); ++p)
          if (!out.pattern.pieces[p].closedJointly)
            throw SolverFailure("piece " + std::to_string(p + 1) + " cannot be closed with its neighbours");
        return pieces;
      }
      ++out.recutRounds;
    }
  };
  PieceSet pieces = flattenUntilAllPass();
  // Pieces too narrow to sew at the sheets' size are joined to a neighbour
  // one at a time and the pattern flattened again; a join that leaves no
  // fewer narrow pieces (the joined piece cut again) is undone. Centre
  // seams between mirrored halves stay.
  std::vector<char> fixed(seams.topo.numEdges(), 0);
  if (out.mirrored)
    for (int e : edgesBetweenHalves(seams.mesh, seams.topo, *r.symmetry)) fixed[e] = 1;
  const double least = std::max(2.0 * r.sheets.allowanceMm, kNarrowestSewnMm) / layoutScale(out.pattern, r.sheets);
  // With mirrored halves the other half's pieces, which the half's images replace.
  std::vector<char> skipped(seams.mesh.numTriangles(), 0);
  if (out.mirrored)
    for (int t = out.mirrored->halfTriangles; t < seams.mesh.numTriangles(); ++t) skipped[t] = 1;
  // Joins the pieces `find` names one at a time, at most `tries` times,
  // keeping a join when fewer such pieces are left once flattened again.
  auto joinPieces = [&](const std::function<std::vector<int>(const Pattern&)>& find, int tries) {
    int kept = 0;
    std::set<NarrowJoin> refused;  // joins that did not help
    std::vector<int> found = find(out.pattern);
    for (int merge = 0; merge < tries && !found.empty(); ++merge) {
      const std::vector<std::uint8_t> kindsBefore = assembly.edgeKinds;
      const std::optional<NarrowJoin> joined =
          mergeNarrowPiece(found, pieces, seams.mesh, seams.topo, fixed, skipped, refused, assembly.edgeKinds);
      if (!joined) break;
      Pattern patternBefore = out.pattern;
      PieceSet piecesBefore = pieces;
      const int roundsBefore = out.recutRounds;
      try {
        pieces = flattenUntilAllPass();
        std::vector<int> after = find(out.pattern);
        if (after.size() < found.size()) {
          found = std::move(after);
          ++kept;
          continue;
        }
      } catch (const SolverFailure&) {  // a join that leaves a piece no disk
      }
      refused.insert(*joined);
      assembly.edgeKinds = kindsBefore;
      out.pattern = std::move(patternBefore);
      pieces = std::move(piecesBefore);
      out.recutRounds = roundsBefore;
    }
    return kept;
  };
  const int joins = static_cast<int>(std::clamp<long long>(
      kNarrowJoinFaces / std::max(1, seams.mesh.numTriangles()), kMinNarrowJoins, kMaxNarrowJoins));
  out.narrowMerged = joinPieces([&](const Pattern& p) { return narrowPieceIndices(p, least); }, joins);
  // Specks (a piece of a triangle or a needle, which no one can cut) are
  // then joined whatever the number of narrow pieces, while a join leaves
  // fewer specks.
  out.specksMerged = joinPieces(speckPieceIndices, 2 * static_cast<int>(speckPieceIndices(out.pattern).size()));
  out.facePiece = std::move(pieces.facePiece);
  out.kinds = std::move(assembly.edgeKinds);
  if (out.mirrored) {
    std::optional<MirroredPieces> symmetric = mirrorPattern(out.pattern, *out.mirrored, out.facePiece, out.kinds,
                                                            *r.symmetry, r.transform, &out.symmetryRefusal);
    if (symmetric) {  // else the pattern stays as flattened, on the mirrored mesh still
      out.pattern = std::move(symmetric->pattern);
      out.facePiece = std::move(symmetric->facePiece);
      out.kinds = std::move(symmetric->kinds);
    }
  }
  out.seconds["flatten_and_layout"] = secondsSince(t);
  return out;
}

PatternResult combineStages(const CandidateStage& candidates, const RemovalStage& removal, const FlattenStage& flat) {
  PatternResult result;
  result.pattern = flat.pattern;
  result.removal = removal.stats;
  result.secondRemoval = removal.second;
  result.seamEdits = removal.edits;
  result.pattern.seamEdits = removal.edits;
  result.recutRounds = flat.recutRounds;
  result.cutToFitFabric = flat.cutToFitFabric;
  result.structureLines = removal.seams.structureLines;
  result.centreSeamShare = removal.centreSeamShare;
  result.mirrorPlanes = removal.mirrorPlanes;
  result.symmetryRefusal = flat.symmetryRefusal;
  result.templateParts = candidates.templateParts;
  result.pattern.templates = candidates.templateUses;
  result.pattern.method = candidates.method;
  result.seamMesh = flattenedSeams(flat, removal.seams).mesh;
  result.seamMeshKinds = flat.kinds;
  // Mean W along the final seams, weighted by length (lower: better placed),
  // and the length of the locked ones among them.
  double weighted = 0, length = 0, locked = 0;
  const SmoothedSeamMesh& seams = flattenedSeams(flat, removal.seams);
  for (int e = 0; e < seams.topo.numEdges(); ++e) {
    if (!flat.kinds[e]) continue;
    const double l = (seams.mesh.positions[seams.topo.edges[e][0]] - seams.mesh.positions[seams.topo.edges[e][1]]).norm();
    weighted += l * seams.w[e];
    length += l;
    if (flat.kinds[e] & kLocked) locked += l;
  }
  result.pattern.meanSeamCost = length > 0 ? weighted / length : 0.0;
  // The centre seams' share of the seams as shipped (pulled taut, from the
  // second removal where it was kept, with the pattern stage's cuts). Without
  // edits the centre seams are the only locks; with them hand locks are too,
  // and the share stays the unedited removal's on the candidates' mesh.
  if (removal.centreSeamShare > 0 && removal.edits.empty() && length > 0) result.centreSeamShare = locked / length;
  result.pattern.candidateZigZagRatio = candidates.zigZagRatio;
  result.pattern.zigZagRatio = removal.zigZagRatio;
  for (const auto& seconds : {candidates.seconds, removal.seconds, flat.seconds})
    for (const auto& [stage, s] : seconds) result.pattern.seconds[stage] = s;
  return result;
}

PatternResult makePattern(const PatternRequest& r) {
  const CandidateStage candidates = findSeamCandidates(r);
  const RemovalStage removal = removeSeams(candidates.seams, r);
  FlattenStage flat = flattenPieces(removal.seams, r);
  const auto t = std::chrono::steady_clock::now();
  layoutPattern(flat.pattern, r.sheets);
  flat.seconds["layout"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  return combineStages(candidates, removal, flat);
}

}  // namespace plush
