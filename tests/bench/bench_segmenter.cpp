// The learned segmenter: loading the shipped weights, the network on one
// cloud, the whole segmentation of the sample teddy (six frames, four clouds,
// votes, graph cut) beside the SDF segmentation, and a training step.
#include "learn/PointNetSegmenter.h"
#include "learn/SegmenterTraining.h"
#include "mesh/MeshReader.h"
#include "parts/LearnedParts.h"
#include "parts/RefineSegmentation.h"
#include "parts/ToyPoints.h"
#include "seams/SegmentationParts.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

using namespace plush;

namespace {

void BM_LoadSegmenter(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(PointNetSegmenter::load(shippedSegmenterPath()));
}

void BM_SegmenterOneCloud(benchmark::State& state) {
  const PointNetSegmenter net = PointNetSegmenter::load(shippedSegmenterPath());
  ToyPointOptions options;
  options.points = static_cast<int>(state.range(0));
  const std::vector<PointCloud> clouds = {toyPoints(makeToyModel(3), options)};
  for (auto _ : state) benchmark::DoNotOptimize(net.probabilities(clouds));
}

void BM_SegmentTeddy(benchmark::State& state, bool learned) {
  const std::string path = std::string(PLUSH_SAMPLES_DIR) + "/bear.off";
  if (!std::filesystem::exists(path)) return state.SkipWithError("sample mesh missing: run ./run.sh samples");
  const TriMesh mesh = readMesh(path);
  const MeshTopology topo = buildTopology(mesh);
  const PointNetSegmenter& net = shippedSegmenter();
  for (auto _ : state) {
    const std::vector<int> parts = learned ? segmentLearned(mesh, topo, net).facePart
                                           : refineParts(mesh, topo, segmentParts(mesh).facePart);
    state.counters["parts"] = static_cast<double>(*std::max_element(parts.begin(), parts.end()) + 1);
  }
  state.counters["faces"] = mesh.numTriangles();
}

void BM_TrainingStep(benchmark::State& state) {
  PointNetSegmenter net;
  const ToyTrainingSet set;
  SegmenterTrainingOptions options;
  options.steps = 1;
  std::uint64_t index = 0;
  for (auto _ : state)
    trainSegmenter(net, [&](int, int) { return trainingCloud(set, index++); }, options);
}

}  // namespace

BENCHMARK(BM_LoadSegmenter)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmenterOneCloud)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentTeddy, learned, true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SegmentTeddy, sdf, false)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_TrainingStep)->Unit(benchmark::kMillisecond)->Iterations(20);
