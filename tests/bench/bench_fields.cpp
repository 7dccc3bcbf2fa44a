// Timings of the field stages on the paper's meshes (Google Benchmark).
// ./run.sh bench   (bars: all fields of bear < 2 s, triceratops < 0.4 s; the
// whole pattern of triceratops < 1 s, bear < 5 s)
#include "PlushPipeline.h"
#include "fields/ConformalFactor.h"
#include "fields/Curvature.h"
#include "fields/EdgeWeights.h"
#include "fields/ExtremePoints.h"
#include "fields/Skeleton.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshTopology.h"
#include "mesh/MeshRepair.h"
#include "mesh/Prepare.h"
#include "PolyDataConversion.h"
#include "RemeshedMesh.h"
#include "parts/EditPart.h"
#include "parts/MakeToy.h"
#include "parts/RefineSegmentation.h"
#include "seams/SeamGraph.h"
#include "seams/SeamStraightening.h"
#include "seams/SegmentationParts.h"
#include "SeamLines.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushSeamCandidates.h"

#include <vtkPolyData.h>

#include <Eigen/Geometry>
#include <malloc.h>
#include <sys/resource.h>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>

using namespace plush;

namespace {

const TriMesh& rawSample(const std::string& name) {
  static std::map<std::string, TriMesh> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, readMesh(std::string(PLUSH_SAMPLES_DIR) + "/" + name)).first;
  return it->second;
}

const TriMesh& preparedSample(const std::string& name) {
  static std::map<std::string, TriMesh> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, prepareMesh(rawSample(name), name).mesh).first;
  return it->second;
}

bool available(benchmark::State& state, const std::string& name) {
  if (std::filesystem::exists(std::string(PLUSH_SAMPLES_DIR) + "/" + name)) return true;
  state.SkipWithError("sample mesh missing: run ./run.sh samples");
  return false;
}

// The sample's fields, and its pattern, in `pipeline`.
void loadSample(PlushPipeline& pipeline, const std::string& name) {
  pipeline.setInputFile(std::string(PLUSH_SAMPLES_DIR) + "/" + name);
  pipeline.update();
}

PatternResult patternSample(PlushPipeline& pipeline, const std::string& name) {
  loadSample(pipeline, name);
  return pipeline.makePattern();
}

void BM_Read(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  for (auto _ : state) benchmark::DoNotOptimize(readMesh(std::string(PLUSH_SAMPLES_DIR) + "/" + name));
}

void BM_Prepare(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  const TriMesh& raw = rawSample(name);
  for (auto _ : state) benchmark::DoNotOptimize(prepareMesh(raw, name));
}

void BM_Curvature(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  const TriMesh& m = preparedSample(name);
  for (auto _ : state) benchmark::DoNotOptimize(computeCurvature(m));
}

void BM_ConformalFactorAndExtremePoints(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  const TriMesh& m = preparedSample(name);
  for (auto _ : state)
    benchmark::DoNotOptimize(findExtremePoints(buildTopology(m), computeConformalFactor(m)));
}

void BM_Skeleton(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  const TriMesh& m = preparedSample(name);
  for (auto _ : state) benchmark::DoNotOptimize(computeSkeleton(m));
}

void BM_EdgeWeights(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  const TriMesh& m = preparedSample(name);
  const SkeletonField s = computeSkeleton(m);
  const Eigen::VectorXd h = computeCurvature(m).mean;
  std::vector<Eigen::Vector3d> axes;
  for (const auto& b : s.bones.bones) axes.push_back(b.direction);
  for (auto _ : state) {
    const MeshTopology topo = buildTopology(m);
    benchmark::DoNotOptimize(computeEdgeWeights(m, topo, h, axes, s.weights));
  }
}

// The whole field pipeline as the CLI runs it, file reading included.
void BM_PipelineAllFields(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  for (auto _ : state) {
    PlushPipeline pipeline;
    loadSample(pipeline, name);
    benchmark::DoNotOptimize(pipeline.fields());
  }
}

// Re-running after alpha changes: what the workbench's slider costs.
void BM_PipelineAlphaChange(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  PlushPipeline pipeline;
  loadSample(pipeline, name);
  double alpha = 0.3;
  for (auto _ : state) {
    alpha = alpha == 0.3 ? 0.4 : 0.3;
    pipeline.setAlpha(alpha);
    pipeline.update();
  }
}

// The whole `plushlab pattern` work: fields, seams, removal, flattening, layout.
void BM_PipelinePattern(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  for (auto _ : state) {
    PlushPipeline pipeline;
    const PatternResult result = patternSample(pipeline, name);
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    state.counters["removal_s"] = result.pattern.seconds.at("seam_removal");
  }
}

// The whole pattern with one option changed: what the option costs.
void patternWithOption(benchmark::State& state, const std::string& name, bool Parameters::*option) {
  if (!available(state, name)) return;
  for (auto _ : state) {
    PlushPipeline pipeline;
    Parameters p = pipeline.parameters();
    p.*option = true;
    pipeline.setParameters(p);
    const PatternResult result = patternSample(pipeline, name);
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    state.counters["removal_s"] = result.pattern.seconds.at("seam_removal");
    state.counters["darts"] = result.removal.dartsOpened;
    state.counters["bay_cuts"] = result.removal.baysCut;
    state.counters["rerouted"] = result.removal.seamsRerouted;
    state.counters["recut_rounds"] = result.recutRounds;
  }
}

// --darts: seams the removal cannot take whole go in part.
void BM_PipelinePatternWithDarts(benchmark::State& state, const std::string& name) {
  patternWithOption(state, name, &Parameters::darts);
}

// --bay-cuts: a seam may go with a shorter cut from the bay where its
// piece's outline would cross itself.
void BM_PipelinePatternWithBayCuts(benchmark::State& state, const std::string& name) {
  patternWithOption(state, name, &Parameters::bayCuts);
}

// --reroute-seams: seams that open a tube move to cheaper paths along it.
void BM_PipelinePatternWithRerouteSeams(benchmark::State& state, const std::string& name) {
  patternWithOption(state, name, &Parameters::rerouteSeams);
}

// New seams and pieces after alpha changes in a running pipeline (bar: bear
// < 2 s): EdgeWeights and the pattern stage re-run, nothing upstream.
void BM_PatternAfterAlphaChange(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  PlushPipeline pipeline;
  patternSample(pipeline, name);
  double alpha = 0.3;
  for (auto _ : state) {
    alpha = alpha == 0.3 ? 0.4 : 0.3;
    pipeline.setAlpha(alpha);
    pipeline.update();
    const PatternResult result = pipeline.makePattern();
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    // The last alpha's stages, to see where the time goes.
    for (const auto& [stage, seconds] : result.pattern.seconds) state.counters[stage + "_s"] = seconds;
  }
}

// A seam edit in the workbench (restore the candidate farthest from the
// seams, then undo it): the seam removal (twice with edits: once without, to
// know what the click means), flattening and layout re-run.
void BM_PatternAfterSeamEdit(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  PlushPipeline pipeline;
  patternSample(pipeline, name);
  Parameters plain = pipeline.parameters(), edited = plain;
  edited.seamEdits = {{SeamEdit::Action::Restore,
                       plush::testing::removedCandidatePoint(pipeline.seamCandidatesFilter()->GetOutput(2),
                                                             pipeline.flattenFilter()->GetOutput(2))}};
  bool edit = false;
  for (auto _ : state) {
    edit = !edit;
    pipeline.setParameters(edit ? edited : plain);
    const PatternResult result = pipeline.makePattern();
    if (edit) state.counters["pieces_edited"] = static_cast<double>(result.pattern.pieces.size());
  }
}

// A generated toy: parts meshed, their union (CGAL corefinement), remeshed, labelled.
void BM_MakeToy(benchmark::State& state) {
  for (auto _ : state) {
    const Toy toy = makeToy(static_cast<unsigned>(state.range(0)));
    state.counters["vertices"] = toy.united.numVertices();
    state.counters["parts"] = static_cast<double>(toy.model.parts.size());
  }
}

// Refining a toy's SDF parts (the SDF itself not timed): the boundary
// graph cut alone, or the whole refinement (split at creases, then the cut).
using RefineFunction = std::vector<int> (*)(const TriMesh&, const MeshTopology&, const std::vector<int>&);
std::vector<int> boundariesOnly(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& parts) {
  return refinePartBoundaries(mesh, topo, parts);
}

void BM_Refine(benchmark::State& state, RefineFunction refine) {
  const Toy toy = makeToy(static_cast<unsigned>(state.range(0)));
  const MeshTopology topo = buildTopology(toy.united);
  const SegmentationParts rough = segmentParts(toy.united);
  for (auto _ : state) {
    const std::vector<int> refined = refine(toy.united, topo, rough.facePart);
    state.counters["agreement"] = labelAgreement(toy.united, refined, toy.facePart);
  }
}

// One part of a toy (its first arm) moved, turned and merged back:
// componentization of the part and the rest, the union, the remeshing.
void BM_EditPart(benchmark::State& state) {
  const Toy toy = makeToy(static_cast<unsigned>(state.range(0)));
  TriMesh model = toy.united;
  model.faceLabel = toy.facePart;
  int arm = 0;
  while (toy.model.parts[arm].category != PartCategory::Arm) ++arm;
  PartPlacement placement;
  placement.translation = Eigen::Vector3d(0, 0, -0.05);
  placement.rotationDegrees = Eigen::Vector3d(0, 10, 0);
  for (auto _ : state) {
    const EditedModel edited = editPart(model, toy.facePart, arm, placement);
    state.counters["faces"] = edited.mesh.numTriangles();
  }
}

// Part boundaries as structure lines on the toy's SDF parts: the spline,
// its projection and tracing, and the refinement of the mesh along them.
void BM_StructureLines(benchmark::State& state) {
  const Toy toy = makeToy(static_cast<unsigned>(state.range(0)));
  const MeshTopology topo = buildTopology(toy.united);
  const std::vector<int> parts = refinePartBoundaries(toy.united, topo, segmentParts(toy.united).facePart);
  std::vector<std::uint8_t> kinds(topo.numEdges(), 0);
  for (int e = 0; e < topo.numEdges(); ++e)
    if (topo.edgeFaces[e].size() == 2 && parts[topo.edgeFaces[e][0]] != parts[topo.edgeFaces[e][1]]) kinds[e] = kSegmentation;
  const std::vector<SeamSegment> segments = seamSegments(toy.united, topo, kinds, edgeLengths(toy.united, topo), {});
  StraightenOptions options;
  options.structureLineKinds = kSegmentation;
  for (auto _ : state) {
    const StraightenedSeams lines = straightenSeams(toy.united, topo, segments, options);
    int drawn = 0;
    for (bool b : lines.structureLine) drawn += b;
    state.counters["segments"] = static_cast<double>(segments.size());
    state.counters["structure_lines"] = drawn;
    state.counters["zigzag"] = zigZagRatio(lines);
  }
}

// A new size (or allowance, notch spacing, fabric): only the layout re-runs
// (scale, allowance, notches, grain, mirror pairs, sewing order, two nestings).
void BM_LayoutAfterSizeChange(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  PlushPipeline pipeline;
  patternSample(pipeline, name);
  Parameters p = pipeline.parameters();
  for (auto _ : state) {
    p.sizeMm = p.sizeMm == 300 ? 310 : 300;
    pipeline.setParameters(p);
    const PatternResult result = pipeline.makePattern();
    state.counters["fabric_use"] = result.pattern.layout.fabricUse;
  }
}

// Writing every output of `plushlab pattern` (JSON, SVG, PDF, DXF, VTK files).
void BM_WritePattern(benchmark::State& state, const std::string& name) {
  if (!available(state, name)) return;
  PlushPipeline pipeline;
  const PatternResult result = patternSample(pipeline, name);
  const std::string dir = (std::filesystem::temp_directory_path() / ("plush-bench-" + std::to_string(getpid()))).string();
  for (auto _ : state) pipeline.writePattern(dir, result, false);
  state.counters["pdf_pages"] = pipeline.pdfLayout().pages;
  std::filesystem::remove_all(dir);
}

// How the whole pattern scales: the teddy remeshed isotropically to about
// state.range(0) vertices (closed mesh: F = 2V, equilateral triangles).
void BM_PatternBySize(benchmark::State& state) {
  if (!available(state, "bear.off")) return;
  const TriMesh mesh = remeshedToVertices(preparedSample("bear.off"), static_cast<double>(state.range(0)));
  for (auto _ : state) {
    PlushPipeline pipeline;
    pipeline.setInputMesh(toPolyData(mesh), "bear-remeshed");
    pipeline.update();
    const PatternResult result = pipeline.makePattern();
    state.counters["vertices"] = mesh.numVertices();
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    for (const char* stage : {"skeleton", "seam_removal", "flatten_and_layout"})
      state.counters[std::string(stage) + "_s"] = result.pattern.seconds.at(stage);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // process peak so far
}

}  // namespace

#define PLUSH_BENCH(fn)                                                               \
  BENCHMARK_CAPTURE(fn, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(fn, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond);

PLUSH_BENCH(BM_Read)
PLUSH_BENCH(BM_Prepare)
PLUSH_BENCH(BM_Curvature)
PLUSH_BENCH(BM_ConformalFactorAndExtremePoints)
PLUSH_BENCH(BM_Skeleton)
PLUSH_BENCH(BM_EdgeWeights)
PLUSH_BENCH(BM_PipelineAllFields)
PLUSH_BENCH(BM_PipelineAlphaChange)
BENCHMARK_CAPTURE(BM_PipelinePattern, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PipelinePattern, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PipelinePatternWithDarts, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PipelinePatternWithDarts, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PipelinePatternWithBayCuts, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PipelinePatternWithBayCuts, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PipelinePatternWithRerouteSeams, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PipelinePatternWithRerouteSeams, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PatternAfterAlphaChange, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PatternAfterAlphaChange, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_CAPTURE(BM_PatternAfterSeamEdit, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PatternAfterSeamEdit, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_MakeToy)->Arg(1)->Arg(7)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_Refine, boundaries, &boundariesOnly)->Arg(1)->Arg(15)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Refine, split_and_boundaries, &refineParts)->Arg(1)->Arg(15)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_EditPart)->Arg(3)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_StructureLines)->Arg(1)->Arg(7)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_LayoutAfterSizeChange, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK_CAPTURE(BM_LayoutAfterSizeChange, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK_CAPTURE(BM_WritePattern, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK_CAPTURE(BM_WritePattern, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(4);

// Ascending sizes, so the process peak memory is that of the run just made.
BENCHMARK(BM_PatternBySize)->Arg(5000)->Arg(20000)->Arg(50000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

// As the plushlab program does (ui/cli/main.cpp): large buffers stay in the heap.
int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
