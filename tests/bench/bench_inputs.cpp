// Reading and checking inputs large in one direction (Google Benchmark): the
// time per corner, face or number stays flat from 10^4 to 10^6 (issue 39,
// item 7). The inputs are those of tests/unit/test_linear_inputs.cpp.
#include "LargeInputs.h"
#include "fields/MirrorPlane.h"
#include "mesh/MeshCheck.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshTopology.h"

#include <benchmark/benchmark.h>

using namespace plush;

namespace {

// One face of N corners (a pyramid over it): read and checked.
void BM_ReadAndCheckFaceOfNCorners(benchmark::State& state) {
  const std::string off = testing::pyramidOverOnePolygonOff(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const TriMesh mesh = readMeshFromMemory(off, "off", "pyramid.off");
    benchmark::DoNotOptimize(checkMesh(mesh, "pyramid.off").problems.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReadAndCheckFaceOfNCorners)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);

// A cylinder whose caps are polygons of N corners: checked, mirror planes found.
void BM_CheckAndMirrorCylinderWithCapsOfNCorners(benchmark::State& state) {
  const TriMesh mesh =
      readMeshFromMemory(testing::cylinderWithPolygonCapsOff(static_cast<int>(state.range(0))), "off", "c.off");
  for (auto _ : state) {
    benchmark::DoNotOptimize(checkMesh(mesh, "c.off").problems.size());
    benchmark::DoNotOptimize(findMirrorPlanes(mesh).size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CheckAndMirrorCylinderWithCapsOfNCorners)->RangeMultiplier(10)->Range(2000, 200000)->Unit(benchmark::kMillisecond);

// A vertex of N faces: the topology.
void BM_TopologyOfVertexOfNFaces(benchmark::State& state) {
  const TriMesh cone = testing::doubleCone(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(buildTopology(cone).numEdges());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_TopologyOfVertexOfNFaces)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);

// An edge of N faces: the check.
void BM_CheckEdgeOfNFaces(benchmark::State& state) {
  const TriMesh pages = testing::book(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(checkMesh(pages, "book.off").problems.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CheckEdgeOfNFaces)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);

// An OBJ vertex line of N numbers.
void BM_ReadObjVertexLineOfNNumbers(benchmark::State& state) {
  const std::string obj = testing::objLongVertexLine(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(readMeshFromMemory(obj, "obj", "v.obj").numVertices());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReadObjVertexLineOfNNumbers)->RangeMultiplier(10)->Range(100000, 10000000)->Unit(benchmark::kMillisecond);

}  // namespace
