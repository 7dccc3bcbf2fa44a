// The second half of the pipeline in one call: seam candidates, greedy
// removal, pattern assembly (DESIGN.md section 4, "Seam candidates" to
// "Flatten"), with the seconds of each stage.
#pragma once

#include "Choices.h"
#include "mesh/MeshTopology.h"
#include "mesh/Normalize.h"
#include "pattern/AssemblePattern.h"
#include "pattern/Layout.h"
#include "pattern/Pattern.h"
#include "seams/CentreSeams.h"
#include "seams/MirroredSeams.h"
#include "seams/SeamEdit.h"
#include "seams/SeamRemoval.h"
#include "seams/RemovalOnTautSeams.h"
#include "seams/SmoothSeams.h"
#include "templates/TemplateSeams.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace plush {

struct PatternRequest {
  const TriMesh* mesh = nullptr;       // prepared (normalised) mesh
  SeamMethod method = SeamMethod::Appearance;
  std::shared_ptr<const TemplateLibrary> templates;  // the template method's library
  std::map<int, std::string> templateChoices;        // part -> template name, instead of the best
  NormalizeTransform transform;
  std::vector<double> w;               // seam cost per buildTopology(*mesh) edge
  std::vector<int> extremePoints;      // vertices
  bool structuralSeams = true;         // shortest paths under W between the extreme points as candidates
  bool segmentation = false;           // add part boundaries (CGAL SDF segmentation) as candidates
  int segmentationClusters = 5;
  double segmentationSmoothing = 0.26;
  bool refineParts = true;             // parts split at creases, boundaries moved onto them by graph cuts
  bool partSides = true;               // the parts method: parts cut into sides and pads first (parts/PartSides)
  Segmenter segmenter = Segmenter::Sdf;  // the parts' segmenter (the SDF's clusters and smoothing are its options)
  // The model's parts (per triangle of mesh) from an earlier run on the same
  // mesh with the same segmentation options, used instead of segmenting
  // again (they do not depend on W); empty: segment.
  std::vector<int> facePart;
  std::string meshName;
  int inputVertices = 0, inputFaces = 0;
  bool smoothSeams = true;             // straighten the final seams, refine the mesh along them
  // A mirror-symmetric toy gets centre-front and centre-back seams on its
  // mirror plane, kept by the removal (seams/CentreSeams); by default only a
  // toy with one mirror plane better than the others (centreSeamPlane).
  CentreSeamMode centreSeams = CentreSeamMode::Bilateral;
  // The mesh was made symmetric (mesh/SymmetricSurface): the centre seams
  // run between its halves, and the pattern is the half's pieces and their
  // mirror images (seams/MirroredSeams, pattern/MirrorPattern).
  std::optional<MirrorSymmetry> symmetry;
  SeamRemovalOptions removal;
  // The removal runs again from its seams pulled taut, where they shipped
  // longer than taut, and the shorter seams are kept (seams/RemovalOnTautSeams);
  // not without smoothSeams.
  bool secondRemoval = true;
  std::vector<SeamEdit> seamEdits;     // by hand: locks before the removal, removes and restores after it
  PatternOptions layout;
  LayoutOptions sheets;                // makePattern: the layout of the sheets
  int threads = 2;
};

struct PatternResult {
  Pattern pattern;
  // The mesh the pattern was cut from: the input refined along the smoothed
  // seams (or the input itself without smoothing), and its seam edges (the
  // final ones, recuts included).
  TriMesh seamMesh;
  std::vector<std::uint8_t> seamMeshKinds;
  SeamRemovalStats removal;
  TautSeamRemoval secondRemoval;               // the removal again on the taut seams (its seams not held here)
  std::vector<SeamEditOutcome> seamEdits;    // what became of each of the request's seam edits
  int recutRounds = 0;                       // assemblies redone after cutting failing pieces
  int cutToFitFabric = 0;                    // pieces among them cut for being wider than the fabric
  int structureLines = 0;                    // final seam segments that are part boundaries drawn as structure lines
  double centreSeamShare = 0.0;              // centre seams' share of the seams shipped (with edits: of the unedited removal's); 0: none
  int mirrorPlanes = 0;                      // the mesh's mirror planes as good as its best (centreSeamPlane; 0 with centre seams off)
  std::string symmetryRefusal;               // on a symmetric mesh: why the pieces are not mirror pairs; empty: they are
  std::vector<PartTemplate> templateParts;   // the template method: what each part was given
};

/// Stage 1: the seam candidates (and part boundaries with segmentation),
/// pulled taut with the mesh refined along them.
struct CandidateStage {
  SmoothedSeamMesh seams;                  // on the mesh refined along them
  double zigZagRatio = 1.0;                // edge paths' length / pulled taut
  std::map<std::string, double> seconds;
  std::vector<PartTemplate> templateParts;  // the template method: per part, its templates
  std::vector<Pattern::TemplateUse> templateUses;  // the same by name, for pattern.json
  SeamMethod method = SeamMethod::Appearance;      // the request's
  std::vector<int> facePart;                       // the parts the seams were found from (per triangle); empty: none
};
/// With the template method: the model's parts (modelParts), their boundaries
/// and the template seams, all kept by the removal (which only cuts pieces
/// that do not flatten). Throws InvalidInput without a library.
CandidateStage findSeamCandidates(const PatternRequest& request);

/// Stage 2: the greedy removal on the candidates' mesh (with the request's
/// seam edits around it), then what it kept pulled taut again (pieces
/// re-checked).
struct RemovalStage {
  SmoothedSeamMesh seams;
  SeamRemovalStats stats;
  std::vector<SeamEditOutcome> edits;  // one per request.seamEdits
  double zigZagRatio = 1.0;  // shipped length / pulled taut
  std::map<std::string, double> seconds;
  // The removal without edits, on the candidates' mesh (what edits mean).
  std::vector<std::uint8_t> unedited;
  SeamRemovalStats uneditedStats;
  std::vector<int> centreEdges;  // the centre seams' edges (kept by the removal, edited or not); empty: none
  double centreSeamShare = 0.0;  // centre seams' share of the unedited removal's seams on the candidates' mesh; 0: none (not asked for, or no mirror plane)
  int mirrorPlanes = 0;          // the mesh's mirror planes as good as its best (centreSeamPlane; 0 with centre seams off)
  TautSeamRemoval second;          // the removal again on the taut seams; its seams are in `seams` when taken
};
/// `previous`: an earlier stage of the same candidates and removal options,
/// whose removal without edits is taken instead of run again (an edit and
/// its undo in the workbench).
RemovalStage removeSeams(const SmoothedSeamMesh& candidates, const PatternRequest& request,
                         const RemovalStage* previous = nullptr);

/// The widest flat piece the removal leaves for the sheets' fabric
/// (SeamRemovalOptions::maxPieceWidth), in the units of `mesh`: a little
/// under fabricRoomAcross, for the joint closing moves pieces.
double pieceWidthBound(const TriMesh& mesh, const LayoutOptions& sheets);

/// Whether removing seams for `sheets` instead of the sheets `stage` was
/// made for could give another result: the width bound refused a piece, or
/// the new one is narrower than a piece that passed.
bool removalDependsOnSheets(const RemovalStage& stage, const LayoutOptions& sheets);

/// Stage 3: every piece flattened, closed jointly, laid out; pieces that fail
/// after the joint closing are cut again. Uses the request's transform,
/// names, layout and h, not its mesh.
struct FlattenStage {
  Pattern pattern;
  std::vector<std::uint8_t> kinds;  // per edge of seams.mesh: the final seams, recuts included
  std::vector<int> facePiece;       // per triangle of seams.mesh
  int recutRounds = 0;
  int cutToFitFabric = 0;           // pieces cut because the sheets' fabric was too narrow for them
  int narrowMerged = 0;             // pieces too narrow to sew joined to a neighbour
  int specksMerged = 0;             // specks (pattern/MergeNarrowPieces) joined to a neighbour
  std::map<std::string, double> seconds;
  // With the request's symmetry: the mesh the pieces were cut from (the
  // half's seams and their images; kinds and facePiece are per its edges
  // and triangles), else none, and then why not when there was a symmetry.
  std::optional<MirroredSeamMesh> mirrored;
  std::string symmetryRefusal;
};
/// The mesh a flatten stage's kinds and facePiece refer to.
inline const SmoothedSeamMesh& flattenedSeams(const FlattenStage& stage, const SmoothedSeamMesh& removed) {
  return stage.mirrored ? stage.mirrored->seams : removed;
}
FlattenStage flattenPieces(const SmoothedSeamMesh& seams, const PatternRequest& request);

/// Whether flattening for `sheets` could give another pattern than `stage`:
/// it cut a piece to fit, or one of its pieces does not fit them.
bool flatteningDependsOnSheets(const FlattenStage& stage, const LayoutOptions& sheets);

/// The pattern with everything its outputs need, from the three stages.
PatternResult combineStages(const CandidateStage& candidates, const RemovalStage& removal, const FlattenStage& flat);

/// The three stages in a row and the layout of the sheets. Throws
/// SolverFailure when a stage fails, InvalidInput when a piece does not fit
/// across the fabric.
PatternResult makePattern(const PatternRequest& request);

}  // namespace plush
