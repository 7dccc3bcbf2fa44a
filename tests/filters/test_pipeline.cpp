// PlushPipeline: arrays named as in DESIGN.md and re-execution counts.
#include "PatternExport.h"
#include "PlushPipeline.h"
#include "PolyDataConversion.h"
#include "SeamLines.h"
#include "Shapes.h"
#include "mesh/Errors.h"
#include "vtkPlushConformalFactor.h"
#include "vtkPlushCurvature.h"
#include "vtkPlushEdgeWeights.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushLayout.h"
#include "vtkPlushPatternData.h"
#include "vtkPlushSeamCandidates.h"
#include "vtkPlushSeamRemoval.h"
#include "vtkPlushPrepare.h"
#include "vtkPlushSkeleton.h"

#include <gtest/gtest.h>

#include <array>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

using namespace plush;

namespace {

struct Counts {
  int prepare, curvature, conformal, skeleton, edges;
  bool operator==(const Counts& o) const {
    return prepare == o.prepare && curvature == o.curvature && conformal == o.conformal &&
           skeleton == o.skeleton && edges == o.edges;
  }
};

std::ostream& operator<<(std::ostream& os, const Counts& c) {
  return os << "prepare " << c.prepare << ", curvature " << c.curvature << ", conformal " << c.conformal
            << ", skeleton " << c.skeleton << ", edges " << c.edges;
}

Counts counts(PlushPipeline& p) {
  return {p.prepareFilter()->GetExecutionCount(), p.curvatureFilter()->GetExecutionCount(),
          p.conformalFactorFilter()->GetExecutionCount(), p.skeletonFilter()->GetExecutionCount(),
          p.edgeWeightsFilter()->GetExecutionCount()};
}

class Pipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    pipeline.setInputMesh(toPolyData(shapes::capsule(1.2, 0.4, 0.08)), "capsule");
    pipeline.update();
  }
  PlushPipeline pipeline;
};

}  // namespace

TEST_F(Pipeline, OutputsCarryTheArraysOfDesign) {
  vtkPolyData* f = pipeline.fields();
  ASSERT_GT(f->GetNumberOfPoints(), 100);
  for (const char* name : {"MeanCurvature", "GaussianCurvature", "ConformalFactor", "ExtremePoint", "BoneIds",
                           "BoneWeights", "BoneDirection", "SeamCost", "SourceVertex"})
    EXPECT_NE(f->GetPointData()->GetArray(name), nullptr) << name;
  EXPECT_EQ(f->GetPointData()->GetArray("BoneIds")->GetNumberOfComponents(), 4);
  EXPECT_EQ(f->GetPointData()->GetArray("BoneWeights")->GetNumberOfComponents(), 4);
  EXPECT_EQ(f->GetPointData()->GetArray("BoneDirection")->GetNumberOfComponents(), 3);
  EXPECT_NE(f->GetCellData()->GetArray("SourceFace"), nullptr);
  EXPECT_NE(f->GetCellData()->GetArray("FaceLabel"), nullptr);
  EXPECT_NE(f->GetFieldData()->GetArray("NormalizeScale"), nullptr);
  vtkPolyData* e = pipeline.edges();
  for (const char* name : {"Wg", "Ws", "Wc", "W"}) {
    ASSERT_NE(e->GetCellData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(e->GetCellData()->GetArray(name)->GetNumberOfTuples(), e->GetNumberOfCells());
  }
  // Euler: E = V + F - 2 on a sphere-like surface.
  EXPECT_EQ(e->GetNumberOfCells(), f->GetNumberOfPoints() + f->GetNumberOfCells() - 2);
  EXPECT_GE(pipeline.skeleton()->GetNumberOfCells(), 1);
  // The capsule's two ends are its only protrusions (ExtremeKind -1).
  vtkDataArray* kind = pipeline.extremePoints()->GetPointData()->GetArray("ExtremeKind");
  ASSERT_NE(kind, nullptr);
  int tips = 0;
  for (vtkIdType i = 0; i < kind->GetNumberOfTuples(); ++i) tips += kind->GetTuple1(i) == -1;
  EXPECT_EQ(tips, 2);
}

TEST_F(Pipeline, AlphaBetaGammaRerunOnlyTheEdgeWeights) {
  const Counts first = counts(pipeline);
  EXPECT_EQ(first, (Counts{1, 1, 1, 1, 1}));
  pipeline.update();
  EXPECT_EQ(counts(pipeline), first);
  pipeline.setAlpha(0.5);
  pipeline.update();
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 1, 1, 2}));
  pipeline.setBeta(0.9);
  pipeline.setGamma(0.1);
  pipeline.update();
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 1, 1, 3}));
  pipeline.setGamma(0.1);  // the same value: nothing to do
  pipeline.update();
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 1, 1, 3}));
}

TEST_F(Pipeline, ExtremePointThresholdDoesNotRerunTheSkeleton) {
  pipeline.setExtremeMinMagnitude(0.2);
  pipeline.update();
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 2, 1, 2}));
  pipeline.setBoneSmoothing(0.05);
  pipeline.update();
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 2, 2, 3}));
}

TEST_F(Pipeline, ChangingAlphaChangesWButNotWs) {
  vtkDataArray* w = pipeline.edges()->GetCellData()->GetArray("W");
  const double w0 = w->GetTuple1(5), ws0 = pipeline.edges()->GetCellData()->GetArray("Ws")->GetTuple1(5);
  pipeline.setAlpha(2.0);
  pipeline.update();
  EXPECT_NE(pipeline.edges()->GetCellData()->GetArray("W")->GetTuple1(5), w0);
  EXPECT_DOUBLE_EQ(pipeline.edges()->GetCellData()->GetArray("Ws")->GetTuple1(5), ws0);
}

TEST(PipelineErrors, RefusedMeshThrowsInvalidInputWithTheName) {
  TriMesh open = shapes::icosphere(2);
  open.triangles.pop_back();
  PlushPipeline pipeline;
  pipeline.setInputMesh(toPolyData(open), "open-sphere");
  try {
    pipeline.update();
    FAIL() << "no refusal";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("open-sphere"), std::string::npos) << e.what();
  }
  EXPECT_EQ(pipeline.curvatureFilter()->GetErrorKind(), 0);
  EXPECT_EQ(pipeline.fields()->GetNumberOfPoints(), 0);
  // With hole filling the same mesh goes through.
  pipeline.setFillHoles(true);
  pipeline.update();
  EXPECT_GT(pipeline.fields()->GetNumberOfPoints(), open.numVertices() - 1);
}

// A fabric narrower than some piece (but wide enough for the toy) is the
// removal's business: a 300 mm ball's pieces are wider than 320 mm fabric
// takes, so the removal and the flattening run again and every piece fits;
// back on 1100 mm fabric they run again too (the bound had refused pieces).
TEST(PipelineSheets, AFabricNarrowerThanAPieceRerunsTheRemovalAndEveryPieceFits) {
  PlushPipeline pipeline;
  pipeline.setInputMesh(toPolyData(shapes::icosphere(4)), "ball");
  pipeline.update();
  const PatternResult wide = pipeline.makePattern();
  const int removals = pipeline.seamRemovalFilter()->GetExecutionCount();
  Parameters p = pipeline.parameters();
  p.fabricWidthMm = 320;
  pipeline.setParameters(p);
  PatternResult narrow;
  ASSERT_NO_THROW(narrow = pipeline.makePattern());
  EXPECT_EQ(pipeline.seamRemovalFilter()->GetExecutionCount(), removals + 1);
  EXPECT_EQ(pipeline.flattenFilter()->GetExecutionCount(), removals + 1);
  EXPECT_GT(narrow.pattern.pieces.size(), wide.pattern.pieces.size());
  EXPECT_GT(narrow.removal.widthRefusals, 0);
  const LayoutOptions sheets = pipeline.layoutFilter()->GetOptions();
  for (const PatternPiece& piece : narrow.pattern.pieces) EXPECT_TRUE(fitsAcrossFabric(piece, 1.0, sheets)) << piece.id;
  p.fabricWidthMm = 1100;
  pipeline.setParameters(p);
  const PatternResult again = pipeline.makePattern();
  EXPECT_EQ(pipeline.seamRemovalFilter()->GetExecutionCount(), removals + 2);
  EXPECT_EQ(again.pattern.pieces.size(), wide.pattern.pieces.size());
}

TEST(PipelineErrors, NoInputIsAClearError) {
  PlushPipeline pipeline;
  EXPECT_THROW(pipeline.update(), InvalidInput);
}

// The seam stages are filters too: each runs again only when its inputs or
// one of its own parameters changed.
TEST_F(Pipeline, SeamStagesRerunOnlyWhatDependsOnAChange) {
  auto runs = [&] {
    return std::array<int, 4>{pipeline.seamCandidatesFilter()->GetExecutionCount(),
                              pipeline.seamRemovalFilter()->GetExecutionCount(),
                              pipeline.flattenFilter()->GetExecutionCount(),
                              pipeline.layoutFilter()->GetExecutionCount()};
  };
  auto change = [&](auto edit) {
    Parameters p = pipeline.parameters();
    edit(p);
    pipeline.setParameters(p);
    pipeline.update();
    return pipeline.makePattern();
  };
  const PatternResult first = pipeline.makePattern();
  EXPECT_EQ(runs(), (std::array<int, 4>{1, 1, 1, 1}));
  EXPECT_GE(first.pattern.pieces.size(), 1u);
  // The stages' outputs: candidates with their segment arrays, pieces, the layout's lines.
  vtkPolyData* candidates = pipeline.seamCandidatesFilter()->GetOutput(2);
  EXPECT_GT(candidates->GetNumberOfCells(), 0);
  for (const char* name : {"SeamType", "SegmentId", "SegmentCost"})
    EXPECT_NE(candidates->GetCellData()->GetArray(name), nullptr) << name;
  EXPECT_NE(pipeline.flattenFilter()->GetOutput(0)->GetCellData()->GetArray("PieceId"), nullptr);
  EXPECT_NE(pipeline.layoutFilter()->GetOutput(1)->GetCellData()->GetArray("LineKind"), nullptr);
  EXPECT_EQ(pipeline.layoutFilter()->GetOutput(0)->GetCellData()->GetArray("PieceId")->GetRange()[1] + 1,
            static_cast<double>(first.pattern.pieces.size()));
  pipeline.makePattern();
  EXPECT_EQ(runs(), (std::array<int, 4>{1, 1, 1, 1}));
  // Size, allowance and notches are the layout's alone: nothing is flattened again.
  const PatternResult smaller = change([](Parameters& p) { p.sizeMm = 200; });
  EXPECT_EQ(runs(), (std::array<int, 4>{1, 1, 1, 2}));
  EXPECT_NEAR(smaller.pattern.layout.sizeMm, 200.0, 1e-9);
  EXPECT_NEAR(smaller.pattern.seamLengthMm, first.pattern.seamLengthMm * 200.0 / 300.0, 1e-6 * first.pattern.seamLengthMm);
  change([](Parameters& p) { p.allowanceMm = 10; });
  EXPECT_EQ(runs(), (std::array<int, 4>{1, 1, 1, 3}));
  change([](Parameters& p) { p.h = 0.04; });
  EXPECT_EQ(runs(), (std::array<int, 4>{1, 2, 2, 4}));
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 1, 1, 1}));  // no field stage ran
  EXPECT_FALSE(pipeline.seamCandidatesFilter()->GetPartsReused());
  const std::vector<int> parts = pipeline.seamCandidatesFilter()->GetStage().facePart;
  ASSERT_FALSE(parts.empty());  // the parts method segments
  change([](Parameters& p) { p.alpha = 0.6; });
  EXPECT_EQ(runs(), (std::array<int, 4>{2, 3, 3, 5}));
  EXPECT_EQ(counts(pipeline), (Counts{1, 1, 1, 1, 2}));
  // The parts do not depend on W: taken from the run before, not segmented again.
  EXPECT_TRUE(pipeline.seamCandidatesFilter()->GetPartsReused());
  EXPECT_EQ(pipeline.seamCandidatesFilter()->GetStage().facePart, parts);
  // Another segmentation is segmented anew.
  change([](Parameters& p) { p.segmentationClusters = 3; });
  EXPECT_FALSE(pipeline.seamCandidatesFilter()->GetPartsReused());
  EXPECT_EQ(runs(), (std::array<int, 4>{3, 4, 4, 6}));
  // A narrower fabric that still takes every piece (the capsule's are under
  // 250 mm across with their allowance): the layout's alone too.
  change([](Parameters& p) { p.fabricWidthMm = 330; });
  EXPECT_EQ(runs(), (std::array<int, 4>{3, 4, 4, 7}));
}

// A seam edit is the removal's parameter: the candidates are not sought again.
TEST_F(Pipeline, ASeamEditRerunsTheRemovalAndWhatFollowsOnly) {
  const PatternResult first = pipeline.makePattern();
  Parameters p = pipeline.parameters();
  p.seamEdits = {{SeamEdit::Action::Restore,
                  plush::testing::removedCandidatePoint(pipeline.seamCandidatesFilter()->GetOutput(2),
                                                        pipeline.seamRemovalFilter()->GetOutput(2))}};
  pipeline.setParameters(p);
  pipeline.update();
  const PatternResult edited = pipeline.makePattern();
  EXPECT_EQ(pipeline.seamCandidatesFilter()->GetExecutionCount(), 1);
  EXPECT_EQ(pipeline.seamRemovalFilter()->GetExecutionCount(), 2);
  EXPECT_EQ(pipeline.layoutFilter()->GetExecutionCount(), 2);
  ASSERT_EQ(edited.pattern.seamEdits.size(), 1u);
  EXPECT_TRUE(edited.pattern.seamEdits[0].applied) << edited.pattern.seamEdits[0].message;
  EXPECT_GT(edited.pattern.seamLengthMm, first.pattern.seamLengthMm);
  // The same edits again: nothing runs.
  pipeline.setParameters(p);
  pipeline.makePattern();
  EXPECT_EQ(pipeline.seamRemovalFilter()->GetExecutionCount(), 2);
  // Without them: the first pattern again.
  pipeline.setParameters(Parameters{});
  EXPECT_EQ(pipeline.makePattern().pattern.seamLengthMm, first.pattern.seamLengthMm);
}

// Cancel (the workbench's button) stops a run at the next stage; the stages it
// skipped run next time, and the result is that of an uncancelled run.
TEST(PipelineCancel, StopsAtTheNextStageAndTheNextRunCompletes) {
  PlushPipeline cancelled, plain;
  for (PlushPipeline* p : {&cancelled, &plain}) p->setInputMesh(toPolyData(shapes::capsule(1.2, 0.4, 0.08)), "capsule");
  cancelled.requestCancel();
  EXPECT_THROW(cancelled.update(), Cancelled);
  EXPECT_EQ(cancelled.edgeWeightsFilter()->GetErrorKind(), vtkPlushAlgorithm::CancelledError);
  cancelled.clearCancel();
  cancelled.update();
  plain.update();
  const PatternResult a = cancelled.makePattern(), b = plain.makePattern();
  EXPECT_EQ(a.pattern.pieces.size(), b.pattern.pieces.size());
  EXPECT_DOUBLE_EQ(a.pattern.seamLengthMm, b.pattern.seamLengthMm);
  // Cancelled in the seam stages: the fields stay, the seam stages run again.
  const int skeletonRuns = cancelled.skeletonFilter()->GetExecutionCount();
  Parameters p = cancelled.parameters();
  p.h = 0.04;
  cancelled.setParameters(p);
  cancelled.requestCancel();
  EXPECT_THROW(cancelled.makePattern(), Cancelled);
  cancelled.clearCancel();
  // The next run, as the workbench makes it: the fields first (a seam
  // stage's cancel from the last run is not this run's), then the pattern.
  EXPECT_NO_THROW(cancelled.update());
  EXPECT_GE(cancelled.makePattern().pattern.pieces.size(), 1u);
  EXPECT_EQ(cancelled.skeletonFilter()->GetExecutionCount(), skeletonRuns);
}

// The filters in a plain VTK pipeline, wired by hand as a VTK user would,
// without PlushPipeline: each takes what it needs from its inputs, and the
// layout takes the pattern from the data it is given, whoever made it.
TEST(PlainPipeline, TheFiltersWiredByHandMakeAPatternAndTheLayoutTakesItFromItsInput) {
  vtkNew<vtkPlushPrepare> prepare;
  vtkNew<vtkPlushCurvature> curvature;
  vtkNew<vtkPlushConformalFactor> conformal;
  vtkNew<vtkPlushSkeleton> skeleton;
  vtkNew<vtkPlushEdgeWeights> weights;
  vtkNew<vtkPlushSeamCandidates> candidates;
  vtkNew<vtkPlushSeamRemoval> removal;
  vtkNew<vtkPlushFlatten> flatten;
  vtkNew<vtkPlushLayout> layout;
  prepare->SetInputData(toPolyData(shapes::capsule(1.2, 0.4, 0.08)));
  curvature->SetInputConnection(prepare->GetOutputPort());
  conformal->SetInputConnection(curvature->GetOutputPort());
  skeleton->SetInputConnection(prepare->GetOutputPort());
  weights->SetInputConnection(0, conformal->GetOutputPort(0));
  weights->SetInputConnection(1, skeleton->GetOutputPort(0));
  for (int port : {0, 1}) candidates->SetInputConnection(port, weights->GetOutputPort(port));
  candidates->SetInputConnection(2, conformal->GetOutputPort(1));
  for (int port : {0, 1}) removal->SetInputConnection(port, candidates->GetOutputPort(port));
  removal->SetInputConnection(2, conformal->GetOutputPort(1));
  for (int port : {0, 1}) flatten->SetInputConnection(port, removal->GetOutputPort(port));
  flatten->SetInputConnection(2, conformal->GetOutputPort(1));
  layout->SetInputConnection(0, flatten->GetOutputPort(1));
  layout->Update();
  ASSERT_EQ(layout->GetErrorKind(), vtkPlushAlgorithm::NoError) << layout->GetErrorMessage();
  const std::size_t pieces = layout->GetPattern().pieces.size();
  ASSERT_GT(pieces, 0u);
  EXPECT_GT(layout->GetOutput(0)->GetNumberOfCells(), 0);

  // The flat pieces handed over as data, with no filter upstream.
  vtkNew<vtkPolyData> handed;
  handed->ShallowCopy(flatten->GetOutput(1));
  vtkPlushPatternData::Attach(handed, flatten->GetStage().pattern);
  vtkNew<vtkPlushLayout> alone;
  alone->SetInputData(handed);
  alone->SetSizeMm(450);
  alone->Update();
  ASSERT_EQ(alone->GetErrorKind(), vtkPlushAlgorithm::NoError) << alone->GetErrorMessage();
  EXPECT_EQ(alone->GetPattern().pieces.size(), pieces);
  EXPECT_NEAR(alone->GetPattern().layout.sizeMm, 450, 1e-9);

  // Data that carries no pattern is refused with the reason.
  vtkNew<vtkPolyData> bare;
  bare->ShallowCopy(flatten->GetOutput(1));
  vtkNew<vtkPlushLayout> refused;
  refused->SetInputData(bare);
  refused->Update();
  EXPECT_EQ(refused->GetErrorKind(), vtkPlushAlgorithm::InvalidInputError);
  EXPECT_NE(std::string(refused->GetErrorMessage()).find("carries no pattern"), std::string::npos)
      << refused->GetErrorMessage();
}

// A drawing path with fewer than two points (nothing to draw) is left out of
// pattern_lines.vtp: as a line cell of no points it crashed VTK's writer
// (the wrapped patch-23.off's pattern).
TEST(PatternLines, PathsWithoutTwoPointsAreLeftOut) {
  plush::PatternDrawing drawing;
  drawing.pieces.resize(1);
  plush::DrawPath square;
  square.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  square.closed = true;
  plush::DrawPath empty, dot;
  dot.points = {{5, 5}};
  drawing.pieces[0].paths = {empty, square, dot};
  const vtkSmartPointer<vtkPolyData> lines = plush::drawingLines(drawing);
  ASSERT_EQ(lines->GetNumberOfCells(), 1);
  EXPECT_EQ(lines->GetCell(0)->GetNumberOfPoints(), 5);  // closed: the first point again
  EXPECT_EQ(lines->GetCellData()->GetArray("LineKind")->GetNumberOfTuples(), 1);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(lines);
  writer->WriteToOutputStringOn();
  EXPECT_EQ(writer->Write(), 1);
}
