// The default pattern (parts, made symmetric) of the sample teddy and
// triceratops from the file, and a new pattern after a change of gamma (the
// workbench's live tuning: the fields' last stage, the seams and the
// flattening run again, the parts are taken from the run before).
#include "PlushPipeline.h"
#include "vtkPlushSeamCandidates.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace plush;

namespace {

std::string samplePath(const std::string& name) { return std::string(PLUSH_SAMPLES_DIR) + "/" + name; }

void BM_DefaultPattern(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("sample mesh missing: run ./run.sh samples");
  for (auto _ : state) {
    PlushPipeline pipeline;
    pipeline.setInputFile(samplePath(name));
    pipeline.update();
    const PatternResult result = pipeline.makePattern();
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    state.counters["mirrored"] = result.pattern.maker.mirroredShare;
    for (const char* stage : {"prepare", "segmentation", "seam_removal", "flatten_and_layout"})
      if (result.pattern.seconds.count(stage)) state.counters[std::string(stage) + "_s"] = result.pattern.seconds.at(stage);
  }
}

void BM_PatternAfterAGammaChange(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(samplePath(name))) return state.SkipWithError("sample mesh missing: run ./run.sh samples");
  PlushPipeline pipeline;
  pipeline.setInputFile(samplePath(name));
  pipeline.update();
  pipeline.makePattern();
  double gamma = pipeline.parameters().gamma;
  for (auto _ : state) {
    gamma = gamma < 0.5 ? gamma + 0.1 : gamma - 0.1;
    pipeline.setGamma(gamma);
    pipeline.update();
    const PatternResult result = pipeline.makePattern();
    state.counters["pieces"] = static_cast<double>(result.pattern.pieces.size());
    state.counters["parts_reused"] = pipeline.seamCandidatesFilter()->GetPartsReused() ? 1.0 : 0.0;
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_DefaultPattern, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_DefaultPattern, triceratops, std::string("triceratops.off"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PatternAfterAGammaChange, bear, std::string("bear.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
