// vtkPlushSeamRemoval: the greedy removal under the developability bound,
// worst segment first, then the kept seams pulled taut again with every
// piece re-checked (core: pattern/MakePattern.h removeSeams).
//
// Input ports 0 and 1: a mesh with seams and its edges (vtkPlushSeamCandidates'
// ports 0 and 1). Input port 2: the extreme points (MeshVertex; they end
// segments). Seam edits by hand go around the removal. Output ports 0 and
// 1: the mesh refined along the final seams and its edges with W and
// SeamType. Output port 2: the final seams as lines with SeamType,
// SegmentId, SegmentCost.
#pragma once

#include "vtkPlushAlgorithm.h"

#include "pattern/MakePattern.h"

#include <array>

class vtkPlushSeamRemoval : public vtkPlushAlgorithm {
 public:
  static vtkPlushSeamRemoval* New();
  vtkTypeMacro(vtkPlushSeamRemoval, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Largest area change |A2D - A3D| / A3D of a piece. Default 0.05.
  vtkSetClampMacro(H, double, 1e-3, 0.5);
  vtkGetMacro(H, double);
  /// Largest mean local area distortion of a piece. Default 0.175.
  vtkSetClampMacro(MaxDistortion, double, 1e-3, 0.5);
  vtkGetMacro(MaxDistortion, double);
  /// Part boundaries (SeamType bit 2) are never removed. Default off.
  vtkSetMacro(KeepPartBoundaries, bool);
  vtkGetMacro(KeepPartBoundaries, bool);
  // Centre-front and centre-back seams on a symmetric toy's mirror plane,
  // kept by the removal (seams/CentreSeams): off, bilateral (only a toy with
  // one mirror plane better than the others) or any plane. Default bilateral.
  vtkSetEnumMacro(CentreSeams, plush::CentreSeamMode);
  vtkGetEnumMacro(CentreSeams, plush::CentreSeamMode);
  /// A segment that cannot go whole may go in part, the rest left as a
  /// dart. Default off.
  vtkSetMacro(Darts, bool);
  vtkGetMacro(Darts, bool);
  /// A segment whose removal leaves an outline crossing at a bay may go with
  /// a shorter cut from the bay (seams/BayCut.h). Default off.
  vtkSetMacro(BayCuts, bool);
  vtkGetMacro(BayCuts, bool);
  /// After the removal, a long seam that opens a tube of its piece may move
  /// to a cheaper path between the tube's loops. Default off.
  vtkSetMacro(RerouteSeams, bool);
  vtkGetMacro(RerouteSeams, bool);
  /// Where the kept seams ship longer than pulled taut, run the removal again
  /// from the taut seams and keep the shorter (seams/RemovalOnTautSeams.h). Default on.
  vtkSetMacro(SecondRemoval, bool);
  vtkGetMacro(SecondRemoval, bool);
  /// Pull the kept seams taut again. Default on.
  vtkSetMacro(SmoothSeams, bool);
  vtkGetMacro(SmoothSeams, bool);
  /// Threads of the piece checks (the result does not depend on it). Default 2.
  vtkSetClampMacro(Threads, int, 1, 64);
  vtkGetMacro(Threads, int);

  /// Seam edits by hand, in the order made (locks before the removal,
  /// removes and restores after it). Modified only when they differ.
  void SetSeamEdits(const std::vector<plush::SeamEdit>& edits);
  const std::vector<plush::SeamEdit>& GetSeamEdits() const { return this->SeamEdits; }

  /// The sheets the pattern is laid out on (vtkPlushLayout::GetOptions()): no
  /// piece is left wider than their fabric takes (SeamRemovalOptions::
  /// maxPieceWidth). Modified only when the new sheets could change the
  /// removal (removalDependsOnSheets).
  void SetSheets(const plush::LayoutOptions& sheets);
  const plush::LayoutOptions& GetSheets() const { return this->Sheets; }

  /// The last successful execution: statistics, what became of each seam
  /// edit, zig-zag, seconds.
  const plush::RemovalStage& GetStage() const { return this->Stage; }

  vtkPlushSeamRemoval(const vtkPlushSeamRemoval&) = delete;
  void operator=(const vtkPlushSeamRemoval&) = delete;

 protected:
  vtkPlushSeamRemoval();
  ~vtkPlushSeamRemoval() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;
  bool NeedsPoints(int port) const override { return port != 2; }

 private:
  double H = 0.05;
  double MaxDistortion = 0.175;
  bool KeepPartBoundaries = false;
  plush::CentreSeamMode CentreSeams = plush::CentreSeamMode::Bilateral;
  bool SmoothSeams = true;
  bool Darts = false;
  bool BayCuts = false;
  bool RerouteSeams = false;
  bool SecondRemoval = true;
  int Threads = 2;
  std::vector<plush::SeamEdit> SeamEdits;
  plush::LayoutOptions Sheets;
  plush::RemovalStage Stage;
  // Counts the sheets that could change the removal (SetSheets); others
  // leave the unedited removal as it is.
  int SheetsThatMatter = 0;
  // What Stage.unedited was removed from: inputs' time, H, MaxDistortion,
  // KeepPartBoundaries, CentreSeams, Darts, BayCuts, RerouteSeams,
  // SecondRemoval, SheetsThatMatter.
  std::array<double, 10> UneditedKey{};
};
