#include "PipelineRunner.h"

#include "mesh/Errors.h"
#include "vtkPlushConformalFactor.h"
#include "vtkPlushCurvature.h"
#include "vtkPlushEdgeWeights.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushLayout.h"
#include "vtkPlushPrepare.h"
#include "vtkPlushSeamCandidates.h"
#include "vtkPlushSeamRemoval.h"
#include "vtkPlushSkeleton.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkPolyData.h>

#include <algorithm>

namespace plush {
namespace {

vtkSmartPointer<vtkPolyData> copyOf(vtkPolyData* data) {
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  if (data) copy->DeepCopy(data);
  return copy;
}

// The filters in pipeline order, as the pipeline's getters give them.
std::vector<vtkAlgorithm*> filtersOf(PlushPipeline& p) {
  return {p.prepareFilter(),         p.curvatureFilter(),     p.conformalFactorFilter(),
          p.skeletonFilter(),        p.edgeWeightsFilter(),   p.seamCandidatesFilter(),
          p.seamRemovalFilter(),     p.flattenFilter(),       p.layoutFilter()};
}

// Which of `filters` each one reads from, from the pipeline's connections.
std::vector<std::vector<int>> inputsOf(const std::vector<vtkAlgorithm*>& filters) {
  std::vector<std::vector<int>> inputs(filters.size());
  for (std::size_t k = 0; k < filters.size(); ++k)
    for (int port = 0; port < filters[k]->GetNumberOfInputPorts(); ++port)
      for (int c = 0; c < filters[k]->GetNumberOfInputConnections(port); ++c) {
        const auto at = std::find(filters.begin(), filters.end(), filters[k]->GetInputAlgorithm(port, c));
        if (at != filters.end()) inputs[k].push_back(static_cast<int>(at - filters.begin()));
      }
  return inputs;
}

}  // namespace

PipelineRunner::PipelineRunner(QObject* parent)
    : QObject(parent), progress_(inputsOf(filtersOf(pipeline_))) {
  watchStages();
}

void PipelineRunner::watchStages() {
  // VTK's executive sends StartEvent, ProgressEvent (0, what the filter
  // reports, 1) and EndEvent around every execution.
  const std::vector<vtkAlgorithm*> filters = filtersOf(pipeline_);
  for (std::size_t k = 0; k < filters.size(); ++k) {
    vtkNew<vtkCallbackCommand> watch;
    watch->SetClientData(this);
    watch->SetCallback([](vtkObject* caller, unsigned long event, void* self, void* data) {
      auto* runner = static_cast<PipelineRunner*>(self);
      const std::vector<vtkAlgorithm*> all = filtersOf(runner->pipeline_);
      const int stage = static_cast<int>(std::find(all.begin(), all.end(), caller) - all.begin());
      if (event == vtkCommand::StartEvent) runner->progress_.stageStarted(stage);
      if (event == vtkCommand::ProgressEvent && data) runner->progress_.stageProgress(stage, *static_cast<double*>(data));
      if (event == vtkCommand::EndEvent) runner->progress_.stageEnded(stage);
      runner->reportProgress();
    });
    for (unsigned long event : {vtkCommand::StartEvent, vtkCommand::ProgressEvent, vtkCommand::EndEvent})
      filters[k]->AddObserver(event, watch);
  }
}

void PipelineRunner::reportProgress() {
  const double fraction = progress_.fraction();
  if (fraction >= 0) emit progressed(runId_, fraction, progress_.stagesEnded(), progress_.stagesAhead());
}

void PipelineRunner::cancel(int runId) {
  int seen = cancelUpTo_.load();
  while (seen < runId && !cancelUpTo_.compare_exchange_weak(seen, runId)) {
  }
  pipeline_.requestCancel();
}

void PipelineRunner::run(int runId, const QString& meshPath, const plush::Parameters& parameters) {
  pipeline_.clearCancel();
  if (runId <= cancelUpTo_.load()) {  // cancelled before it started
    emit cancelled(runId);
    return;
  }
  runId_ = runId;
  progress_.reset();
  pipeline_.setProgressCallback([this, runId](const std::string& stage) {
    emit stageStarted(runId, QString::fromStdString(stage));
  });
  const QString previous = loaded_;
  try {
    if (meshPath != loaded_) {
      pipeline_.setInputFile(meshPath.toStdString());
      loaded_ = meshPath;
    }
    pipeline_.setParameters(parameters);
    pipeline_.update();
    const PatternResult result = pipeline_.makePattern();
    RunOutputs out;
    out.mesh = QString::fromStdString(pipeline_.inputName());
    out.fields = copyOf(pipeline_.fields());
    out.edges = copyOf(pipeline_.edges());
    out.skeleton = copyOf(pipeline_.skeleton());
    out.extremePoints = copyOf(pipeline_.extremePoints());
    out.pieces = copyOf(pipeline_.flattenFilter()->GetOutput(0));
    out.seams = copyOf(pipeline_.flattenFilter()->GetOutput(2));
    out.candidates = copyOf(pipeline_.seamCandidatesFilter()->GetOutput(2));
    out.pieces2d = copyOf(pipeline_.layoutFilter()->GetOutput(0));
    out.lines = copyOf(pipeline_.layoutFilter()->GetOutput(1));
    out.texts = copyOf(pipeline_.layoutFilter()->GetOutput(2));
    out.pattern = result.pattern;
    out.parameters = pipeline_.parameters();
    out.checkText = pipeline_.checkReport().text();
    out.symmetry = pipeline_.symmetrySummary(result);
    for (const auto& [stage, seconds] : result.pattern.seconds) out.seconds.push_back({stage, seconds});
    out.templateParts = result.templateParts;
    if (!out.templateParts.empty())
      for (const SeamTemplate& t : loadTemplateLibrary(parameters.templatesDir)->templates) out.templateNames.push_back(t.name);
    emit finished(runId, out);
  } catch (const Cancelled&) {
    emit cancelled(runId);
  } catch (const std::exception& e) {
    const bool badInput = dynamic_cast<const InvalidInput*>(&e) != nullptr;
    // A new mesh that fails is not kept: the pipeline goes back to the last good one.
    if (loaded_ != previous) {
      loaded_ = previous;
      try {
        if (!previous.isEmpty()) pipeline_.setInputFile(previous.toStdString());
      } catch (const std::exception&) {
        loaded_.clear();
      }
    }
    emit failed(runId, QString::fromStdString(e.what()), badInput);
  }
}

}  // namespace plush
