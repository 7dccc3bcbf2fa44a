// Workbench: the main window. Three views side by side (fields on the mesh,
// seams and pieces in 3D, the pattern in 2D), the parameter panel, the
// stuffed toy in a dock (View > Stuffed toy), and a run of the pipeline on a
// worker thread whenever a parameter changes, with progress, Cancel and
// stage timings. It computes no geometry: it sets
// parameters and shows the pipeline's outputs. It behaves as a desktop
// application does: Save and Save As, a prompt before unsaved edits are
// lost, the window, docks, last folder and parameters remembered
// (WorkbenchSettings), parameter changes on the undo stack, Help > About.
#pragma once

#include "PipelineRunner.h"
#include "parts/EditPart.h"

#include <QElapsedTimer>
#include <QImage>
#include <QMainWindow>
#include <QPoint>
#include <QString>

#include <array>
#include <memory>
#include <vector>

#include <vtkSmartPointer.h>

class QActionGroup;
class QCheckBox;
class QComboBox;
class QDockWidget;
class QLabel;
class QMessageBox;
class QProgressBar;
class QPushButton;
class QTemporaryDir;
class QThread;
class QTimer;
class QUndoCommand;
class QUndoStack;
class QVTKOpenGLNativeWidget;
class vtkCamera;
class vtkCellPicker;
class vtkRenderWindowInteractor;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace plush {

class ParameterPanel;
class PartEditDialog;
class StuffedToyDock;

class Workbench : public QMainWindow {
  Q_OBJECT
 public:
  enum View { FieldsView = 0, SeamsView = 1, PatternView = 2 };

  explicit Workbench(QWidget* parent = nullptr);
  ~Workbench() override;

  /// Opens `path` and runs; a mesh that fails leaves the previous one shown.
  void openMesh(const QString& path);
  /// Opens a project (mesh, parameters, seam edits) and runs; false, with
  /// the error dialog shown, when it cannot be read.
  bool loadProject(const QString& path);
  /// Runs the pipeline with the panel's parameters (queued when one is going).
  void runNow();
  void cancelRun();
  bool running() const { return running_; }
  int shownBone() const { return bone_; }

  /// The view as shown (its framebuffer; `scale` > 1: drawn again at that
  /// many times its size), or all three side by side.
  QImage viewImage(View view, int scale = 1);
  QWidget* viewWidget(View view) const;
  QImage allViewsImage(int scale = 1);
  /// `which`: "fields", "seams", "pattern", "all"; `scale`: times the views' size in pixels.
  bool saveScreenshot(const QString& path, const QString& which, int scale = 1);
  /// The project (mesh, parameters, seam edits) as JSON at `path`, which
  /// becomes the project File > Save writes; a model made by a part edit is
  /// copied beside it, as the project names it. False with `error` set when
  /// it cannot be written.
  bool saveProjectTo(const QString& path, QString* error = nullptr);
  /// File > Save As: the project (`<mesh name>.plushlab.json`) and the
  /// pattern files (as File > Export pattern writes them) into `folder`.
  /// The pattern is written on the pipeline's thread (after the run going, if
  /// one is); patternSaved() says when.
  bool saveAs(const QString& folder, QString* error = nullptr);
  /// The project File > Save writes to (the one loaded or last saved); empty: none yet.
  const QString& projectPath() const { return projectPath_; }
  /// Seam edits or a model edited by parts that no project file holds yet.
  bool hasUnsavedEdits() const;

  /// The settings of the last session (window, docks and, with `parameters`,
  /// the panel's values); from then on this window writes them back when it
  /// closes. A scripted run (the screenshot mode, tests) does not call it, so
  /// it neither reads nor writes them.
  void restoreSettings(bool parameters = true);
  void saveSettings();

  /// The report of what is shown (report.html, report.pdf, pictures) into `directory`;
  /// false with `error` set when it cannot be written.
  bool exportReport(const QString& directory, QString* error = nullptr);

  /// A seam edit at `point` (on the prepared mesh, as the 3D views show it):
  /// pushed on the undo stack and run. A removal or restore the seam
  /// removal refuses is taken back off the stack, with a dialog saying why.
  void editSeam(SeamEdit::Action action, const std::array<double, 3>& point);
  QUndoStack* undoStack() const { return undo_; }

  /// Editing by parts. The parts of the shown model (its face labels, else
  /// the refined segmentation, found once per model); false with `error`
  /// while a run is going or when they cannot be found.
  bool findParts(QString* error = nullptr);
  const ModelParts& parts() const { return parts_; }
  /// Selects the part nearest `point` (on the model as the views show it); -1 when there are no parts.
  int selectPartAt(const std::array<double, 3>& point);
  /// Selects part `part` (drawn yellow in the seams view, named in the dialog); -1 when there is no such part.
  int selectPart(int part);
  int selectedPart() const { return selectedPart_; }
  /// Part `part` moved by `placement` (in the views' units: the model has a
  /// unit diagonal) and merged back; the result becomes the model, on the
  /// undo stack, and runs. False, with `error` (also shown), when refused.
  bool editPart(int part, const PartPlacement& placement, QString* error = nullptr);
  PartEditDialog* partDialog() const { return partDialog_; }
  /// The template method: part `part`'s four best templates of the last run,
  /// best first, as "name (shape S, structure T)"; empty when it got none.
  QStringList templateCandidates(int part) const;
  /// Gives part `part` the template `name` instead of the best (the
  /// template_choices parameter) and runs; false when the last run did not
  /// retrieve templates for that part, or has no template of that name.
  bool chooseTemplate(int part, const QString& name);
  const QString& meshPath() const { return meshPath_; }
  const std::vector<SeamEdit>& seamEdits() const { return seamEdits_; }
  /// The panel's parameters with the seam edits: what runs.
  Parameters currentParameters() const;

  void setField(const QString& arrayName);
  void showCandidates(bool show);
  /// Highlights piece `piece` (index into the pattern's pieces) in the 3D and 2D views; -1: none.
  void selectPiece(int piece);
  int selectedPiece() const { return selectedPiece_; }
  QString readoutText() const;
  ParameterPanel* panel() const { return panel_; }
  /// The stuffed toy (View > Stuffed toy).
  StuffedToyDock* stuffedToyDock() const { return stuffedDock_; }
  /// For tests: the pipeline's execution counts are read while no run is going.
  PipelineRunner* runner() const { return runner_; }
  const RunOutputs& shown() const { return shown_; }
  QString statusText() const;
  /// The last error dialog (non-modal, so scripts and tests go on), or null.
  QMessageBox* errorDialog() const { return errorDialog_; }

 signals:
  void runFinished();
  void runFailed(const QString& message);
  void runCancelled();
  void requestRun(int runId, const QString& meshPath, const plush::Parameters& parameters);
  /// The pattern files of a Save As are in `folder` (or could not be written: `error`).
  void patternSaved(const QString& folder, const QString& error);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;
  /// Asks what to do with unsaved edits (Save, Discard, Cancel) first.
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildViewMenu();
  void rebuildViews();
  vtkSmartPointer<vtkRenderer> makeFieldsRenderer();
  void showRenderer(View view, vtkRenderer* renderer);
  void showError(const QString& title, const QString& message);
  // A mesh refused for what a wrap mends: a non-modal offer to wrap it
  // (the wrap parameter set, the mesh opened again).
  void offerWrap(const QString& mesh, const QString& message);
  void onFinished(int runId, const RunOutputs& outputs);
  void onFailed(int runId, const QString& message, bool badInput);
  void onCancelled(int runId);
  void runEnded();
  /// File > Save: to the current project file, else asks for one; false when nothing was saved.
  bool save();
  /// Asks for a folder and saves into it; false when cancelled or it failed.
  bool chooseSaveAs();
  /// True when there are no unsaved edits, or they were saved or may be discarded.
  bool confirmDiscard();
  void markSaved();
  void chooseProject();
  void exportPattern();
  /// The last run's pattern files into `folder`, on the pipeline's thread.
  void writePattern(const QString& folder, bool forSaveAs);
  /// A parameter change, on the undo stack (which runs it).
  void changeParameters(const Parameters& before, const Parameters& after);
  /// The status bar while running: stage, how far, time so far.
  void showRunStatus();
  /// Drops the seam edit just judged (refused by its run) from the stack.
  void dropRefusedEdit();
  void hover(vtkRenderWindowInteractor* interactor);
  void clickPiece(View view, const QPoint& at);
  /// A click on the model in the seams view with `tool` (a SeamEdit action, or select part).
  void clickModel(const QPoint& at, int tool);
  void showPartDialog();
  QPoint devicePixel(View view, const QPoint& at) const;

  struct ViewWidget {
    QVTKOpenGLNativeWidget* widget = nullptr;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
    vtkSmartPointer<vtkRenderer> renderer;
  };
  ViewWidget views_[3];
  vtkSmartPointer<vtkCamera> camera3d_;  // shared by the fields and seams views
  ParameterPanel* panel_ = nullptr;
  QDockWidget* parametersDock_ = nullptr;
  StuffedToyDock* stuffedDock_ = nullptr;
  QComboBox* field_ = nullptr;
  QCheckBox *extremePoints_ = nullptr, *skeleton_ = nullptr, *candidates_ = nullptr, *distortion_ = nullptr;
  QCheckBox* seamLabels_ = nullptr;
  QLabel* timings_ = nullptr;
  QLabel* readout_ = nullptr;
  vtkSmartPointer<vtkCellPicker> picker_;
  QPoint pressAt_;
  int selectedPiece_ = -1;
  int bone_ = 0;  // the bone whose weight the BoneWeight field shows: the last one under the cursor
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QMessageBox* errorDialog_ = nullptr;
  QThread* thread_ = nullptr;
  PipelineRunner* runner_ = nullptr;
  QString meshPath_, runningMesh_, shownMesh_;  // to run next, running, shown
  int runId_ = 0;
  bool running_ = false, pending_ = false;
  RunOutputs shown_;
  QUndoStack* undo_ = nullptr;
  std::vector<SeamEdit> seamEdits_;  // in the order made; the undo stack's commands add and take them
  QActionGroup* seamTool_ = nullptr;  // what a click in the seams view does: select a piece or edit a seam
  std::vector<SeamEdit> editsToJudge_;  // the edits just after one was made: their run says if it stands
  const QUndoCommand* judged_ = nullptr;  // the command of that edit (parameter changes may come after it)
  QString projectPath_;                 // File > Save writes here
  QString savedMesh_;                   // the model and edits a project file holds (or the model as opened)
  std::vector<SeamEdit> savedEdits_;
  QString patternAfterRun_;             // a Save As made while running: the folder for the pattern when it ends
  int patternWrites_ = 0;               // pattern writes queued on the pipeline's thread, not yet done
  bool remembers_ = false;              // restoreSettings() was called: save them on close
  QElapsedTimer runClock_;              // since the run going started
  QTimer* clock_ = nullptr;             // redraws the time so far while running
  QString stage_;                       // the stage running
  double fraction_ = -1;                // how far the run is, -1: not known yet
  int stagesEnded_ = 0, stagesAhead_ = 0;
  ModelParts parts_;                    // of partsMesh_, the prepared model of partsOf_
  TriMesh partsMesh_;
  QString partsOf_;
  Segmenter partsSegmenter_ = Segmenter::Sdf;  // what parts_ were found by
  int selectedPart_ = -1;
  vtkSmartPointer<vtkPolyData> selectedPartSurface_;  // drawn over the seams view while partsOf_ is shown
  PartEditDialog* partDialog_ = nullptr;
  std::unique_ptr<QTemporaryDir> editedModels_;  // the models made by part edits, for this session
  int editedCount_ = 0;
};

}  // namespace plush
