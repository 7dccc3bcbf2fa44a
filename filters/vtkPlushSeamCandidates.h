// vtkPlushSeamCandidates: shortest paths under W between the extreme points
// (and part boundaries with segmentation), pulled taut on the surface with
// the mesh refined along them (core: pattern/MakePattern.h findSeamCandidates).
//
// Input port 0: the mesh with every field (vtkPlushEdgeWeights' port 0).
// Input port 1: one line per mesh edge with cell data W (its port 1).
// Input port 2: the extreme points, point data MeshVertex (may be empty).
// Output port 0: the mesh refined along the candidates (SourceFace,
// FaceLabel, SourceVertex; the input's NormalizeCenter/Scale field data).
// Output port 1: one line per edge of output 0 with cell data W and SeamType
// (see SeamMeshData.h). Output port 2: the candidate seams as lines with
// SeamType, SegmentId and SegmentCost.
#pragma once

#include "vtkPlushAlgorithm.h"

#include "pattern/MakePattern.h"

#include <cstdint>
#include <tuple>

class vtkPlushSeamCandidates : public vtkPlushAlgorithm {
 public:
  static vtkPlushSeamCandidates* New();
  vtkTypeMacro(vtkPlushSeamCandidates, vtkPlushAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Pull the candidates taut and refine the mesh along them. Default on.
  vtkSetMacro(SmoothSeams, bool);
  vtkGetMacro(SmoothSeams, bool);
  /// Shortest paths between the extreme points as candidates. Default on.
  vtkSetMacro(StructuralSeams, bool);
  vtkGetMacro(StructuralSeams, bool);
  /// Part boundaries (SDF segmentation) as candidates. Default off.
  vtkSetMacro(Segmentation, bool);
  vtkGetMacro(Segmentation, bool);
  vtkSetClampMacro(SegmentationClusters, int, 1, 50);
  vtkGetMacro(SegmentationClusters, int);
  vtkSetClampMacro(SegmentationSmoothing, double, 0.0, 1.0);
  vtkGetMacro(SegmentationSmoothing, double);
  /// Move the part boundaries onto the creases by a graph cut. Default on.
  vtkSetMacro(RefineParts, bool);
  vtkGetMacro(RefineParts, bool);
  /// The parts method: each part cut into its sides (front and back, inner
  /// and outer) and pads before the removal (plush::splitPartSides).
  vtkSetMacro(PartSides, bool);
  vtkGetMacro(PartSides, bool);
  /// The parts' segmenter: the shape diameter function (default) or the
  /// point network (parts/LearnedParts).
  vtkSetEnumMacro(Segmenter, plush::Segmenter);
  vtkGetEnumMacro(Segmenter, plush::Segmenter);
  /// The seam method: the appearance method (default) or the template
  /// method (parts, structure lines, template seams; see pattern/MakePattern.h).
  vtkSetEnumMacro(Method, plush::SeamMethod);
  vtkGetEnumMacro(Method, plush::SeamMethod);
  /// The template library's directory; empty: the shipped one. (VTK's
  /// string macro would mark the filter modified on every call.)
  void SetTemplatesDir(const std::string& dir) {
    if (dir != this->TemplatesDir) this->TemplatesDir = dir, this->Modified();
  }
  const std::string& GetTemplatesDir() const { return this->TemplatesDir; }
  /// Templates picked by hand: "PART=NAME,...".
  void SetTemplateChoices(const std::string& choices) {
    if (choices != this->TemplateChoices) this->TemplateChoices = choices, this->Modified();
  }
  const std::string& GetTemplateChoices() const { return this->TemplateChoices; }
  /// Threads of the shortest paths (the result does not depend on it). Default 2.
  vtkSetClampMacro(Threads, int, 1, 64);
  vtkGetMacro(Threads, int);

  /// The last successful execution: the candidates on the refined mesh,
  /// zig-zag ratio, seconds per step.
  const plush::CandidateStage& GetStage() const { return this->Stage; }
  /// Whether the last run took the model's parts from the run before (the
  /// same mesh and segmentation options: only W changed) instead of
  /// segmenting again.
  bool GetPartsReused() const { return this->PartsReused; }

  vtkPlushSeamCandidates(const vtkPlushSeamCandidates&) = delete;
  void operator=(const vtkPlushSeamCandidates&) = delete;

 protected:
  vtkPlushSeamCandidates();
  ~vtkPlushSeamCandidates() override = default;
  void Execute(vtkPolyData* input, vtkInformationVector* outputVector) override;
  bool NeedsPoints(int port) const override { return port != 2; }  // a sphere has no extreme points

 private:
  bool SmoothSeams = true;
  bool StructuralSeams = true;
  bool Segmentation = false;
  int SegmentationClusters = 5;
  bool RefineParts = true;
  bool PartSides = true;
  plush::Segmenter Segmenter = plush::Segmenter::Sdf;
  double SegmentationSmoothing = 0.26;
  int Threads = 2;
  plush::SeamMethod Method = plush::SeamMethod::Appearance;
  std::string TemplatesDir, TemplateChoices;
  plush::CandidateStage Stage;
  // What the last run's parts were found from: mesh digest, template method,
  // segmentation, clusters, smoothing, refinement, segmenter.
  using PartsKey = std::tuple<std::uint64_t, bool, bool, int, double, bool, plush::Segmenter>;
  PartsKey LastPartsKey{};
  bool PartsReused = false;
};
