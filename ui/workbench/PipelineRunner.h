// PipelineRunner: the workbench's PlushPipeline on a worker thread. A run
// (read if the file changed, update, makePattern) hands the GUI deep copies
// of the outputs, so the views never touch data the pipeline may rewrite.
// Cancel stops the run at the next stage and leaves the last result shown.
// It also says how far a run is (RunProgress over the pipeline's filters).
#pragma once

#include "PlushPipeline.h"
#include "RunProgress.h"

#include <QMetaType>
#include <QObject>
#include <QString>

#include <vtkSmartPointer.h>

#include <atomic>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace plush {

/// What the views show of one finished run.
struct RunOutputs {
  QString mesh;  // file name
  vtkSmartPointer<vtkPolyData> fields, edges, skeleton, extremePoints;
  vtkSmartPointer<vtkPolyData> pieces, seams, candidates, pieces2d, lines, texts;
  Pattern pattern;
  Parameters parameters;
  std::string checkText;                                // the input check, as the CLI prints it
  std::string symmetry;                                 // made symmetric or not, as the CLI says it
  std::vector<std::pair<std::string, double>> seconds;  // per stage of this run
  // The template method: per part, its four best templates and the one used;
  // the library's template names, by index.
  std::vector<PartTemplate> templateParts;
  std::vector<std::string> templateNames;
};

class PipelineRunner : public QObject {
  Q_OBJECT
 public:
  explicit PipelineRunner(QObject* parent = nullptr);

  /// Only while no run is going (the GUI thread reads execution counts in tests).
  PlushPipeline& pipeline() { return pipeline_; }

  /// From the GUI thread: cancel every run up to `runId`.
  void cancel(int runId);

 public slots:
  /// Runs with these parameters on `meshPath` (read again only when it changed).
  void run(int runId, const QString& meshPath, const plush::Parameters& parameters);

 signals:
  void stageStarted(int runId, const QString& stage);
  /// How far run `runId` is: `fraction` in [0, 1] of the `ahead` stages known to run, `ended` of them done.
  void progressed(int runId, double fraction, int ended, int ahead);
  void finished(int runId, const plush::RunOutputs& outputs);
  void failed(int runId, const QString& message, bool badInput);
  void cancelled(int runId);

 private:
  void watchStages();
  void reportProgress();

  PlushPipeline pipeline_;
  RunProgress progress_;
  int runId_ = 0;  // the run going (on the runner's thread)
  QString loaded_;
  std::atomic<int> cancelUpTo_{0};
};

}  // namespace plush

Q_DECLARE_METATYPE(plush::Parameters)
Q_DECLARE_METATYPE(plush::RunOutputs)
