#include "PipelineRunner.h"

#include "mesh/Errors.h"
#include "vtkPlushFlatten.h"
#include "vtkPlushLayout.h"
#include "vtkPlushSeamCandidates.h"

#include <vtkPolyData.h>

namespace plush {
namespace {

vtkSmartPointer<vtkPolyData> copyOf(vtkPolyData* data) {
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  if (data) copy->DeepCopy(data);
  return copy;
}

}  // namespace

PipelineRunner::PipelineRunner(QObject* parent) : QObject(parent) {}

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
