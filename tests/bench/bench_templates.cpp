// The template method: reading and indexing the library, the template seams
// of a toy (componentize, retrieval, sphere maps, mapping, tracing) and the
// whole pattern by templates on the sample teddy.
#include "PlushPipeline.h"
#include "mesh/MeshTopology.h"
#include "parts/MakeToy.h"
#include "templates/SeamTemplate.h"
#include "templates/TemplateSeams.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace plush;

namespace {

void BM_IndexTemplateLibrary(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(indexTemplates(readTemplateLibrary(defaultTemplateDirectory())));
}

void BM_TemplateSeamsOfAToy(benchmark::State& state) {
  const Toy toy = makeToy(static_cast<unsigned>(state.range(0)));
  const MeshTopology topo = buildTopology(toy.united);
  const auto library = loadTemplateLibrary("");
  for (auto _ : state) {
    const TemplateSeamResult result = templateSeams(toy.united, topo, toy.facePart, *library);
    state.counters["parts"] = static_cast<double>(result.parts.size());
  }
  state.counters["vertices"] = toy.united.numVertices();
}

void BM_PatternByTemplates(benchmark::State& state, const std::string& name) {
  const std::string path = std::string(PLUSH_SAMPLES_DIR) + "/" + name;
  if (!std::filesystem::exists(path)) return state.SkipWithError("sample mesh missing: run ./run.sh samples");
  Parameters p;
  p.method = SeamMethod::Template;
  for (auto _ : state) {
    PlushPipeline pipeline;
    pipeline.setParameters(p);
    pipeline.setInputFile(path);
    pipeline.update();
    const PatternResult result = pipeline.makePattern();
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    for (const char* stage : {"segmentation", "template_seams", "seam_removal", "flatten_and_layout"})
      if (result.pattern.seconds.count(stage)) state.counters[std::string(stage) + "_s"] = result.pattern.seconds.at(stage);
  }
}

}  // namespace

BENCHMARK(BM_IndexTemplateLibrary)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TemplateSeamsOfAToy)->Arg(3)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_PatternByTemplates, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PatternByTemplates, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
