// vtkPlushAlgorithm: the common base of PlushLab's filters.
//
// It times each execution, counts executions (the pipeline tests use the
// count to prove that a parameter change re-runs only what depends on it),
// and turns the core's typed exceptions into an error state that
// PlushPipeline reads after Update(): VTK's executive would only print them.
// A filter whose input is empty (an upstream stage failed) produces an empty
// output without running.
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include <atomic>
#include <string>

class vtkPlushAlgorithm : public vtkPolyDataAlgorithm {
 public:
  vtkTypeMacro(vtkPlushAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ErrorKinds { NoError = 0, InvalidInputError = 1, CancelledError = 2, InternalError = 3 };

  /// A flag another thread may set to stop a run: a filter that starts while
  /// it is set produces empty outputs (CancelledError) instead of working.
  /// Setting it does not modify the filter. Null: never cancelled.
  void SetCancelFlag(const std::atomic<bool>* flag) { this->CancelFlag = flag; }

  /// Number of times RequestData ran (including failed runs).
  vtkGetMacro(ExecutionCount, int);
  /// Wall-clock seconds of the last execution.
  vtkGetMacro(LastExecutionSeconds, double);
  /// NoError, InvalidInputError or InternalError for the last execution.
  vtkGetMacro(ErrorKind, int);
  /// The message of the last failure, empty after a successful run.
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  vtkPlushAlgorithm(const vtkPlushAlgorithm&) = delete;
  void operator=(const vtkPlushAlgorithm&) = delete;

 protected:
  vtkPlushAlgorithm() = default;
  ~vtkPlushAlgorithm() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) final;

  /// The work of the filter. Throw plush::InvalidInput or plush::SolverFailure.
  virtual void Execute(vtkPolyData* input, vtkInformationVector* outputVector) = 0;

  /// Whether an empty input should be passed on (true) or fed to Execute (false).
  virtual bool SkipsEmptyInput() const { return true; }
  /// Whether input `port` empty means an upstream stage failed (true), or
  /// may be empty by nature (e.g. a mesh without extreme points).
  virtual bool NeedsPoints(int /*port*/) const { return true; }

  /// Input on `port` during Execute (connection 0), or nullptr.
  vtkPolyData* GetInputPolyData(int port);

  /// For long core loops to watch (may be null); an Execute that stops early
  /// for it throws plush::Cancelled.
  const std::atomic<bool>* GetCancelFlag() const { return this->CancelFlag; }

 private:
  vtkInformationVector** CurrentInputs = nullptr;
  const std::atomic<bool>* CancelFlag = nullptr;
  int ExecutionCount = 0;
  double LastExecutionSeconds = 0.0;
  int ErrorKind = NoError;
  std::string ErrorMessage;
};
