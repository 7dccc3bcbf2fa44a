#include "Workbench.h"

#include "AboutText.h"
#include "FieldView.h"
#include "MeshChangeCommand.h"
#include "ParameterChangeCommand.h"
#include "ParameterPanel.h"
#include "PartEditDialog.h"
#include "PolyDataConversion.h"
#include "PatternView.h"
#include "Report.h"
#include "SeamEditCommand.h"
#include "SeamsView.h"
#include "StuffedToyDock.h"
#include "ViewImage.h"
#include "WorkbenchSettings.h"
#include "mesh/Errors.h"
#include "mesh/MeshWriter.h"
#include "pattern/NarrowPieces.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QScrollArea>
#include <QPushButton>
#include <QSplitter>
#include <QTemporaryDir>
#include <QStatusBar>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

namespace plush {
namespace {
// The seam tool that selects parts (the others are -1, select pieces, and the SeamEdit actions).
constexpr int kSelectPartTool = -2;
}  // namespace

Workbench::Workbench(QWidget* parent) : QMainWindow(parent) {
  qRegisterMetaType<plush::Parameters>("plush::Parameters");
  qRegisterMetaType<plush::RunOutputs>("plush::RunOutputs");
  setWindowTitle("PlushLab workbench[*]");
  setAcceptDrops(true);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  for (auto& view : views_) {
    view.widget = new QVTKOpenGLNativeWidget(splitter);
    view.window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    view.widget->setRenderWindow(view.window);
    view.renderer = vtkSmartPointer<vtkRenderer>::New();
    view.renderer->SetBackground(1, 1, 1);
    view.window->AddRenderer(view.renderer);
    view.widget->setMinimumSize(200, 200);
    splitter->addWidget(view.widget);
  }
  setCentralWidget(splitter);
  // The two 3D views share a camera: turning one turns the other.
  for (int k = 0; k < 2; ++k) {
    vtkNew<vtkCallbackCommand> onMove;
    onMove->SetClientData(&views_[1 - k]);
    onMove->SetCallback([](vtkObject*, unsigned long, void* other, void*) {
      static_cast<ViewWidget*>(other)->window->Render();
    });
    views_[k].window->GetInteractor()->AddObserver(vtkCommand::InteractionEvent, onMove);
  }

  // Hovering an edge (with an edge field shown) reads out its weights; a
  // click on a piece in the seams or pattern view selects it in both.
  picker_ = vtkSmartPointer<vtkCellPicker>::New();
  picker_->SetTolerance(0.004);
  vtkNew<vtkCallbackCommand> onHover;
  onHover->SetClientData(this);
  onHover->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    static_cast<Workbench*>(self)->hover(static_cast<vtkRenderWindowInteractor*>(caller));
  });
  views_[FieldsView].window->GetInteractor()->AddObserver(vtkCommand::MouseMoveEvent, onHover);
  // Clicks are told from drags at the Qt level (the camera style takes VTK's release).
  for (int k : {int(SeamsView), int(PatternView)}) views_[k].widget->installEventFilter(this);

  auto* dock = new QDockWidget("Parameters", this);
  dock->setObjectName("parameters");  // saveState() names docks by their object names
  auto* side = new QWidget(dock);
  auto* layout = new QVBoxLayout(side);
  panel_ = new ParameterPanel(side);
  layout->addWidget(panel_);
  auto* show = new QFormLayout;
  field_ = new QComboBox;
  // Point fields on the mesh, then the edge weights on the edges.
  for (const char* name : {"SeamCost", "MeanCurvature", "GaussianCurvature", "ConformalFactor", kAllBonesField,
                           kBoneWeightField, "W", "Wg", "Ws", "Wc"})
    field_->addItem(name);
  field_->setItemData(field_->findText(kAllBonesField), "the skeleton's bones, each vertex in its bones' colours",
                      Qt::ToolTipRole);
  field_->setItemData(field_->findText(kBoneWeightField), "the weight of the bone under the cursor", Qt::ToolTipRole);
  show->addRow("field", field_);
  extremePoints_ = new QCheckBox("extreme points");
  skeleton_ = new QCheckBox("skeleton");
  candidates_ = new QCheckBox("candidate seams");
  distortion_ = new QCheckBox("pattern by area distortion");
  seamLabels_ = new QCheckBox("seam names on the pattern");
  extremePoints_->setChecked(true);
  skeleton_->setChecked(true);
  for (QCheckBox* box : {extremePoints_, skeleton_, candidates_, distortion_, seamLabels_}) {
    show->addRow(box);
    connect(box, &QCheckBox::toggled, this, &Workbench::rebuildViews);
  }
  connect(field_, &QComboBox::currentTextChanged, this, &Workbench::rebuildViews);
  layout->addLayout(show);
  layout->addStretch(1);
  // Scrolled, so the panel does not set the window's least height (a laptop's screen).
  auto* scroll = new QScrollArea(dock);
  scroll->setWidget(side);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  dock->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  parametersDock_ = dock;
  connect(panel_, &ParameterPanel::edited, this, &Workbench::changeParameters);
  // The stuffed toy, hidden until View > Stuffed toy: each pattern is then
  // stuffed on a thread of its own.
  stuffedDock_ = new StuffedToyDock(this);
  addDockWidget(Qt::RightDockWidgetArea, stuffedDock_);
  stuffedDock_->hide();

  timings_ = new QLabel("open a mesh (File > Open, or drop one here)");
  progress_ = new QProgressBar;
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(220);
  progress_->setVisible(false);
  cancel_ = new QPushButton("Cancel");
  cancel_->setVisible(false);
  connect(cancel_, &QPushButton::clicked, this, &Workbench::cancelRun);
  readout_ = new QLabel;
  statusBar()->addWidget(timings_, 1);
  statusBar()->addPermanentWidget(readout_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);

  thread_ = new QThread(this);
  runner_ = new PipelineRunner;
  runner_->moveToThread(thread_);
  connect(thread_, &QThread::finished, runner_, &QObject::deleteLater);
  connect(this, &Workbench::requestRun, runner_, &PipelineRunner::run, Qt::QueuedConnection);
  connect(runner_, &PipelineRunner::finished, this, &Workbench::onFinished, Qt::QueuedConnection);
  connect(runner_, &PipelineRunner::failed, this, &Workbench::onFailed, Qt::QueuedConnection);
  connect(runner_, &PipelineRunner::cancelled, this, &Workbench::onCancelled, Qt::QueuedConnection);
  connect(runner_, &PipelineRunner::stageStarted, this, [this](int id, const QString& stage) {
    if (id != runId_) return;
    stage_ = stage;
    showRunStatus();
  }, Qt::QueuedConnection);
  connect(runner_, &PipelineRunner::progressed, this, [this](int id, double fraction, int ended, int ahead) {
    if (id != runId_) return;
    fraction_ = fraction, stagesEnded_ = ended, stagesAhead_ = ahead;
    showRunStatus();
  }, Qt::QueuedConnection);
  clock_ = new QTimer(this);
  clock_->setInterval(250);
  connect(clock_, &QTimer::timeout, this, &Workbench::showRunStatus);
  thread_->start();
  undo_ = new QUndoStack(this);
  buildMenus();
  resize(1500, 700);
}

Workbench::~Workbench() {
  // A pattern write still queued (a Save As just before quitting) ends first.
  if (patternWrites_ > 0) QMetaObject::invokeMethod(runner_, [] {}, Qt::BlockingQueuedConnection);
  runner_->cancel(runId_);
  thread_->quit();
  thread_->wait();
}

void Workbench::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open mesh...", this, [this] {
    if (!confirmDiscard()) return;
    const QString path = QFileDialog::getOpenFileName(this, "Open a mesh", settings::lastFolder(),
                                                      "Meshes (*.obj *.off *.ply *.stl *.vtp *.vtk);;All files (*)");
    settings::setLastFolder(path);
    if (!path.isEmpty()) openMesh(path);
  }, QKeySequence::Open);
  QMenu* recent = file->addMenu("Open &recent");
  connect(recent, &QMenu::aboutToShow, this, [this, recent] {
    recent->clear();
    for (const QString& path : settings::recentFiles())
      recent->addAction(path, this, [this, path] {
        if (confirmDiscard()) openMesh(path);
      });
  });
  file->addSeparator();
  QAction* saveAction = file->addAction("&Save project", this, &Workbench::save, QKeySequence::Save);
  saveAction->setStatusTip("the mesh, the parameters and the seam edits, into the project file (asked for the first time)");
  // Explicit: QKeySequence::SaveAs is empty outside GNOME, KDE and macOS.
  QAction* saveAsAction = file->addAction("Save &As...", this, &Workbench::chooseSaveAs, QKeySequence("Ctrl+Shift+S"));
  saveAsAction->setStatusTip("the project and the pattern files into a folder");
  file->addAction("&Load project...", this, &Workbench::chooseProject);
  file->addAction("&Export pattern...", this, &Workbench::exportPattern);
  file->addAction("Export &report...", this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "Write the report into", settings::lastFolder());
    settings::setLastFolder(dir);
    QString error;
    if (!dir.isEmpty() && !exportReport(dir, &error)) showError("Export report", error);
  });
  QMenu* shots = file->addMenu("Save screens&hot");
  for (const char* which : {"fields", "seams", "pattern", "all"})
    shots->addAction(which, this, [this, which] {
      bool ok = false;
      const int scale = QInputDialog::getInt(this, "Save a screenshot", "resolution (times the view's size)", 1, 1, 4, 1, &ok);
      if (!ok) return;
      const QString path = QFileDialog::getSaveFileName(
          this, "Save a screenshot", QDir(settings::lastFolder()).filePath(QString(which) + ".png"), "PNG (*.png)");
      settings::setLastFolder(path);
      if (!path.isEmpty() && !saveScreenshot(path, which, scale)) showError("Screenshot", "could not write " + path);
    });
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu("&View");
  view->setObjectName("viewMenu");

  // Seam editing: a tool says what a click in the seams view does; every
  // edit is on the undo stack.
  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QToolBar* tools = addToolBar("Seam tools");
  tools->setObjectName("seamTools");
  seamTool_ = new QActionGroup(this);
  struct Tool {
    const char* text;
    int action;  // -1: select pieces; kSelectPartTool; else a SeamEdit::Action
    const char* key;  // one letter, as drawing programs give their tools (a spin box with focus keeps its letters)
    const char* tip;
  };
  for (const Tool& tool : {Tool{"Select piece", -1, "S", "a click selects a piece in the 3D and 2D views"},
                           Tool{"Remove seam", int(SeamEdit::Action::Remove), "X",
                                "a click near a seam removes it, if the pieces it joins still lie flat"},
                           Tool{"Restore candidate", int(SeamEdit::Action::Restore), "R",
                                "a click near a grey candidate seam puts it back"},
                           Tool{"Lock seam", int(SeamEdit::Action::Lock), "L",
                                "a click near a candidate or seam locks it: the removal keeps it"},
                           Tool{"Select part", kSelectPartTool, "P",
                                "a click selects the part of the model under it, for Edit > Edit a part"}}) {
    QAction* a = seamTool_->addAction(tool.text);
    a->setCheckable(true);
    a->setData(tool.action);
    a->setShortcut(QKeySequence(tool.key));
    // Tool bar tips do not show shortcuts by themselves.
    const QString tip = QString("%1 (%2): %3").arg(tool.text, a->shortcut().toString(QKeySequence::NativeText), tool.tip);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    a->setChecked(tool.action == -1);
    edit->addAction(a);
    tools->addAction(a);
  }
  // Restoring needs the candidates in sight; selecting a part, the dialog.
  connect(seamTool_, &QActionGroup::triggered, this, [this](QAction* a) {
    if (a->data().toInt() == int(SeamEdit::Action::Restore)) candidates_->setChecked(true);
    if (a->data().toInt() == kSelectPartTool) showPartDialog();
  });
  edit->addSeparator();
  edit->addAction("Edit a &part...", this, &Workbench::showPartDialog);
  edit->addAction("Choose a &template for the selected part...", this, [this] {
    const QStringList items = templateCandidates(selectedPart_);
    if (items.isEmpty())
      return showError("Choose a template",
                       "Select a part first (the Select part tool), with the seam method set to template.");
    bool ok = false;
    const QString item = QInputDialog::getItem(this, "Choose a template",
                                               QString("Template for part %1 (best first):").arg(selectedPart_), items,
                                               0, false, &ok);
    if (ok) chooseTemplate(selectedPart_, item.section(' ', 0, 0));
  });
  tools->addSeparator();
  tools->addAction(undo);
  tools->addAction(redo);

  buildViewMenu();
  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&About PlushLab", this, [this] { QMessageBox::about(this, "About PlushLab", aboutText()); });
  help->addAction("About &Qt", qApp, &QApplication::aboutQt);
}

void Workbench::buildViewMenu() {
  // Every dock and tool bar, so one added later is listed without more code.
  QMenu* view = findChild<QMenu*>("viewMenu");
  for (QDockWidget* dock : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
    QAction* toggle = dock->toggleViewAction();
    if (dock == stuffedDock_) toggle->setStatusTip("the stuffed toy of the pattern, coloured by its distance from the model");
    view->addAction(toggle);
  }
  view->addSeparator();
  for (QToolBar* bar : findChildren<QToolBar*>(QString(), Qt::FindDirectChildrenOnly)) view->addAction(bar->toggleViewAction());
}

void Workbench::openMesh(const QString& path) {
  if (path != meshPath_) {  // edits are points on this mesh
    seamEdits_.clear();
    undo_->clear();
    projectPath_.clear();  // Save would write another model's project
  }
  meshPath_ = path;
  markSaved();  // a model as opened has nothing to save
  runNow();
}

void Workbench::changeParameters(const Parameters& before, const Parameters& after) {
  if (ParameterChangeCommand::same(before, after)) return runNow();
  undo_->push(new ParameterChangeCommand(before, after, [this](const Parameters& p) {
    panel_->setParameters(p);
    runNow();
  }));
}

QStringList Workbench::templateCandidates(int part) const {
  QStringList items;
  for (const PartTemplate& t : shown_.templateParts) {
    if (t.part != part || t.best.empty()) continue;
    for (const TemplateMatch& m : t.best)
      items << QString("%1 (shape %2, structure %3)")
                   .arg(QString::fromStdString(shown_.templateNames.at(m.index)))
                   .arg(m.shape, 0, 'f', 0)
                   .arg(m.structure, 0, 'f', 0);
    break;
  }
  return items;
}

bool Workbench::chooseTemplate(int part, const QString& name) {
  if (templateCandidates(part).isEmpty()) return false;
  const auto& names = shown_.templateNames;
  if (std::find(names.begin(), names.end(), name.toStdString()) == names.end()) return false;
  Parameters p = panel_->parameters();
  std::map<int, std::string> choices = parseTemplateChoices(p.templateChoices, "template choices");
  choices[part] = name.toStdString();
  p.templateChoices.clear();
  for (const auto& [which, chosen] : choices)
    p.templateChoices += (p.templateChoices.empty() ? "" : ",") + std::to_string(which) + "=" + chosen;
  changeParameters(panel_->parameters(), p);
  return true;
}

Parameters Workbench::currentParameters() const {
  Parameters p = panel_->parameters();
  p.seamEdits = seamEdits_;
  return p;
}

void Workbench::editSeam(SeamEdit::Action action, const std::array<double, 3>& point) {
  if (meshPath_.isEmpty()) return;
  auto* command = new SeamEditCommand(seamEdits_, {action, point}, [this] { runNow(); });
  undo_->push(command);
  judged_ = command;
  editsToJudge_ = seamEdits_;
}

void Workbench::runNow() {
  setWindowModified(hasUnsavedEdits());  // every edit comes here
  if (meshPath_.isEmpty()) return;
  if (running_) {  // one run at a time: the latest parameters run next
    pending_ = true;
    return;
  }
  running_ = true;
  ++runId_;
  runningMesh_ = meshPath_;
  stage_ = "starting";
  fraction_ = -1, stagesEnded_ = stagesAhead_ = 0;
  runClock_.start();
  clock_->start();
  progress_->setVisible(true);
  cancel_->setVisible(true);
  showRunStatus();
  emit requestRun(runId_, meshPath_, currentParameters());
}

void Workbench::showRunStatus() {
  if (!running_) return;
  const double seconds = runClock_.elapsed() / 1000.0;
  QString text = "running: " + stage_;
  if (fraction_ >= 0) {
    // Known once a stage has started: the stages downstream of it run too.
    const int percent = static_cast<int>(100 * fraction_ + 0.5);
    progress_->setRange(0, 100);
    progress_->setValue(percent);
    progress_->setFormat(QString("%1 %").arg(percent));  // the stage is in the text beside it
    text += QString(" | %1 of %2 stages done, %3 %").arg(stagesEnded_).arg(stagesAhead_).arg(percent);
  } else {
    progress_->setRange(0, 0);  // busy: reading the mesh, no stage started yet
    progress_->setFormat(stage_);
  }
  progress_->setToolTip(stage_);
  timings_->setText(text + QString(" | %1 s").arg(seconds, 0, 'f', 1));
}

void Workbench::cancelRun() {
  if (!running_) return;
  pending_ = false;
  runner_->cancel(runId_);
}

void Workbench::runEnded() {
  running_ = false;
  clock_->stop();
  progress_->setVisible(false);
  cancel_->setVisible(false);
  if (pending_) {
    pending_ = false;
    runNow();
  }
}

void Workbench::onFinished(int runId, const RunOutputs& outputs) {
  if (runId != runId_) return;
  const bool newMesh = outputs.mesh != shown_.mesh;
  shown_ = outputs;
  shownMesh_ = runningMesh_;
  if (newMesh) camera3d_ = nullptr;  // a new mesh gets a fresh camera
  if (selectedPiece_ >= static_cast<int>(outputs.pattern.pieces.size())) selectedPiece_ = -1;
  settings::addRecentFile(runningMesh_);
  setWindowTitle("PlushLab workbench - " + outputs.mesh + "[*]");
  rebuildViews();
  stuffedDock_->setPattern(outputs.pattern, QString::fromStdString(outputs.parameters.upAxis));
  QString text = QString("%1: %2 pieces, %3 seams").arg(outputs.mesh).arg(outputs.pattern.pieces.size()).arg(outputs.pattern.seams.size());
  double total = 0;
  for (const auto& [stage, seconds] : outputs.seconds) total += seconds;
  text += QString(" | %1 s in all:").arg(total, 0, 'f', 2);
  for (const auto& [stage, seconds] : outputs.seconds)
    if (seconds >= 0.005) text += QString(" %1 %2").arg(QString::fromStdString(stage)).arg(seconds, 0, 'f', 2);
  if (!outputs.symmetry.empty()) text += " | " + QString::fromStdString(outputs.symmetry);
  // Pieces too narrow to sew at this size, as the CLI warns of them.
  const std::string narrow = plush::describeNarrowPieces(outputs.pattern, plush::piecesTooNarrowToSew(outputs.pattern), 3);
  if (!narrow.empty()) text += " | " + QString::fromStdString(narrow);
  // The edit just made: said in the status bar, or refused, taken back off
  // the stack and run again without it.
  const auto& outcomes = outputs.pattern.seamEdits;
  QString refusal;
  if (!outcomes.empty() && outputs.parameters.seamEdits == seamEdits_ && seamEdits_ == editsToJudge_) {
    editsToJudge_.clear();
    const QString message = QString::fromStdString(outcomes.back().message);
    if (outcomes.back().applied)
      text += " | seam edit: " + message;
    else
      refusal = message;
  }
  timings_->setText(text);
  runEnded();
  // A Save As made while this ran: its pattern, once the runs are through.
  if (!patternAfterRun_.isEmpty() && !running_) {
    writePattern(patternAfterRun_, true);
    patternAfterRun_.clear();
  }
  if (!refusal.isEmpty()) {
    dropRefusedEdit();
    showError("Seam edit refused", refusal);
    timings_->setText(text + " | seam edit refused: " + refusal);
  }
  setWindowModified(hasUnsavedEdits());
  emit runFinished();
}

void Workbench::dropRefusedEdit() {
  // Parameter changes made while the edit ran are above it on the stack:
  // undone for the moment, and done again after it is gone.
  int at = -1;
  for (int k = 0; k < undo_->count(); ++k)
    if (undo_->command(k) == judged_) at = k;
  if (at < 0 || at >= undo_->index()) return;  // undone meanwhile: nothing to drop
  const int top = undo_->index();
  undo_->setIndex(at + 1);
  // Dropped from the stack, so Redo does not bring it back. Qt deletes an
  // obsolete command without calling its undo(), so the edit is taken off
  // the list here.
  const std::size_t edits = seamEdits_.size();
  const_cast<QUndoCommand*>(undo_->command(at))->setObsolete(true);
  undo_->undo();
  judged_ = nullptr;
  if (seamEdits_.size() == edits) {
    seamEdits_.pop_back();
    runNow();
  }
  undo_->setIndex(top - 1);
}

void Workbench::onFailed(int runId, const QString& message, bool badInput) {
  if (runId != runId_) return;
  // The mesh shown stays the one parameters apply to (unless another was opened meanwhile).
  if (meshPath_ == runningMesh_) {
    meshPath_ = shownMesh_;
    if (savedMesh_ == runningMesh_) savedMesh_ = meshPath_;  // the failed file was never an edit
  }
  if (!patternAfterRun_.isEmpty()) timings_->setText("pattern not written: the run failed");
  patternAfterRun_.clear();
  runEnded();
  if (badInput && message.contains("--wrap") && !panel_->parameters().wrap)
    offerWrap(runningMesh_, message);
  else
    showError(badInput ? "The mesh cannot be used" : "The run failed", message);
  timings_->setText("failed: " + message.left(120));
  emit runFailed(message);
}

void Workbench::onCancelled(int runId) {
  if (runId != runId_) return;
  timings_->setText("cancelled; showing the previous result");
  patternAfterRun_.clear();  // the pattern would be the previous parameters'
  runEnded();
  emit runCancelled();
}

void Workbench::showError(const QString& title, const QString& message) {
  // Non-modal: a script or a test is not blocked, and the text is the CLI's.
  if (!errorDialog_) errorDialog_ = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  errorDialog_->setWindowTitle(title);
  errorDialog_->setText(message);
  errorDialog_->setModal(false);
  errorDialog_->show();
}

void Workbench::offerWrap(const QString& mesh, const QString& message) {
  auto* box = new QMessageBox(QMessageBox::Question, "The mesh cannot be used as it is", message, QMessageBox::NoButton, this);
  box->setObjectName("wrapOffer");
  box->setInformativeText("Wrap it into one closed surface and pattern that? The wrap (CGAL's alpha wrap) lies about "
                          "0.03 % of the model's diagonal outside it, closes holes and bridges gaps narrower than "
                          "about 2 % of the diagonal.");
  QPushButton* wrap = box->addButton("Wrap and pattern", QMessageBox::AcceptRole);
  box->addButton(QMessageBox::Cancel);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  connect(box, &QMessageBox::buttonClicked, this, [this, wrap, mesh](QAbstractButton* clicked) {
    if (clicked != wrap) return;
    Parameters p = panel_->parameters();
    p.wrap = true;
    panel_->setParameters(p);
    openMesh(mesh);
  });
  box->show();
}

void Workbench::showCandidates(bool show) { candidates_->setChecked(show); }

void Workbench::setField(const QString& arrayName) {
  if (field_->findText(arrayName) < 0) field_->addItem(arrayName);
  field_->setCurrentText(arrayName);
}

vtkSmartPointer<vtkRenderer> Workbench::makeFieldsRenderer() {
  FieldViewOptions fieldOptions;
  fieldOptions.array = field_->currentText().toStdString();
  fieldOptions.bone = std::max(0, bone_);
  fieldOptions.meshOpacity = skeleton_->isChecked() ? 0.6 : 1.0;
  const bool edgeField = shown_.edges && shown_.edges->GetCellData()->GetArray(fieldOptions.array.c_str());
  if (edgeField) fieldOptions.underlay = shown_.fields;
  return makeFieldView(edgeField ? shown_.edges.Get() : shown_.fields.Get(),
                       extremePoints_->isChecked() ? shown_.extremePoints.Get() : nullptr,
                       skeleton_->isChecked() ? shown_.skeleton.Get() : nullptr, fieldOptions);
}

void Workbench::showRenderer(View view, vtkRenderer* renderer) {
  views_[view].window->RemoveRenderer(views_[view].renderer);
  views_[view].renderer = renderer;
  views_[view].window->AddRenderer(renderer);
  views_[view].window->Render();
  views_[view].widget->update();
}

void Workbench::rebuildViews() {
  if (!shown_.fields) return;
  auto fields = makeFieldsRenderer();
  SeamsViewOptions seamOptions;
  seamOptions.showCandidates = candidates_->isChecked();
  seamOptions.highlightPiece = selectedPiece_;
  if (partsOf_ == shownMesh_) seamOptions.highlightSurface = selectedPartSurface_;
  auto seams = makeSeamsView(shown_.pieces, shown_.seams, shown_.candidates, seamOptions);
  PatternViewOptions patternOptions;
  patternOptions.byDistortion = distortion_->isChecked();
  patternOptions.seamLabels = seamLabels_->isChecked();
  patternOptions.highlightPiece = selectedPiece_;
  auto pattern = makePatternView(shown_.pieces2d, shown_.lines, shown_.texts, patternOptions);
  if (!camera3d_) {
    // The model stands along its up axis; look at it from the front.
    setCameraAxes(fields, sideView(panel_->parameters().upAxis, "front"));
    camera3d_ = fields->GetActiveCamera();
    // The view fits the mesh's height; a view narrower than tall must fit its width.
    const QSize size = views_[FieldsView].widget->size();
    if (size.height() > 0 && size.width() < size.height()) camera3d_->Zoom(double(size.width()) / size.height());
  } else {
    fields->SetActiveCamera(camera3d_);
  }
  {
    const QSize size = views_[PatternView].widget->size();
    if (size.height() > 0 && size.width() < size.height())
      pattern->GetActiveCamera()->Zoom(double(size.width()) / size.height());
  }
  seams->SetActiveCamera(camera3d_);
  vtkSmartPointer<vtkRenderer> renderers[3] = {fields, seams, pattern};
  for (int k = 0; k < 3; ++k) showRenderer(static_cast<View>(k), renderers[k]);
}

void Workbench::hover(vtkRenderWindowInteractor* interactor) {
  int* at = interactor->GetEventPosition();
  if (!picker_->Pick(at[0], at[1], 0, views_[FieldsView].renderer)) return readout_->clear();
  vtkDataSet* picked = picker_->GetDataSet();
  const vtkIdType cell = picker_->GetCellId();
  if (field_->currentText() == kBoneWeightField) {
    // The weight of the bone under the cursor: redrawn when that bone changes.
    const int bone = strongestBone(shown_.fields, picker_->GetPointId());
    if (bone >= 0) readout_->setText(QString("bone %1").arg(bone));
    if (bone >= 0 && bone != bone_) {
      bone_ = bone;
      auto fields = makeFieldsRenderer();
      fields->SetActiveCamera(camera3d_);
      showRenderer(FieldsView, fields);
    }
    return;
  }
  if (!picked || cell < 0 || !picked->GetCellData()->GetArray("W")) return readout_->clear();
  QString text = QString("edge %1:").arg(cell);
  for (const char* name : {"Wg", "Ws", "Wc", "W"})
    if (vtkDataArray* a = picked->GetCellData()->GetArray(name)) text += QString(" %1 %2").arg(name).arg(a->GetTuple1(cell), 0, 'g', 4);
  readout_->setText(text);
}

bool Workbench::eventFilter(QObject* watched, QEvent* event) {
  for (int k : {int(SeamsView), int(PatternView)}) {
    if (watched != views_[k].widget) continue;
    auto* mouse = dynamic_cast<QMouseEvent*>(event);
    if (!mouse || mouse->button() != Qt::LeftButton) break;
    if (event->type() == QEvent::MouseButtonPress) pressAt_ = mouse->pos();
    if (event->type() == QEvent::MouseButtonRelease && (mouse->pos() - pressAt_).manhattanLength() <= 2) {
      const int tool = seamTool_->checkedAction() ? seamTool_->checkedAction()->data().toInt() : -1;
      if (k == SeamsView && (tool == kSelectPartTool || tool >= 0))
        clickModel(mouse->pos(), tool);
      else
        clickPiece(static_cast<View>(k), mouse->pos());
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

QPoint Workbench::devicePixel(View view, const QPoint& at) const {
  // VTK counts device pixels from the bottom.
  const double ratio = views_[view].widget->devicePixelRatioF();
  return QPoint(static_cast<int>(at.x() * ratio), static_cast<int>((views_[view].widget->height() - 1 - at.y()) * ratio));
}

void Workbench::clickModel(const QPoint& at, int tool) {
  const QPoint pixel = devicePixel(SeamsView, at);
  if (!picker_->Pick(pixel.x(), pixel.y(), 0, views_[SeamsView].renderer) || picker_->GetCellId() < 0) {
    timings_->setText(tool == kSelectPartTool ? "select part: click on the model"
                                              : "seam edit: click on the model, near the seam");
    return;
  }
  const double* p = picker_->GetPickPosition();
  if (tool == kSelectPartTool)
    selectPartAt({p[0], p[1], p[2]});
  else
    editSeam(static_cast<SeamEdit::Action>(tool), {p[0], p[1], p[2]});
}

bool Workbench::findParts(QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (running_ || shownMesh_.isEmpty() || shownMesh_ != meshPath_) return fail("wait for the run to finish");
  const Segmenter segmenter = panel_->parameters().segmenter;
  if (partsOf_ == shownMesh_ && partsSegmenter_ == segmenter) return true;
  statusBar()->showMessage("finding the parts of " + QFileInfo(shownMesh_).fileName() + "...");
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    partsMesh_ = toTriMesh(runner_->pipeline().preparedMesh());
    parts_ = modelParts(partsMesh_, segmenter);
    partsOf_ = shownMesh_;
    partsSegmenter_ = segmenter;
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    return fail(QString("the parts cannot be found: ") + e.what());
  }
  QApplication::restoreOverrideCursor();
  selectedPart_ = -1;
  selectedPartSurface_ = nullptr;
  statusBar()->showMessage(QString("%1 parts from the %2").arg(parts_.parts).arg(QString::fromStdString(parts_.source)));
  return true;
}

int Workbench::selectPartAt(const std::array<double, 3>& point) {
  QString error;
  if (!findParts(&error)) {
    timings_->setText("select part: " + error);
    return -1;
  }
  return selectPart(partNear(partsMesh_, parts_.facePart, Eigen::Vector3d(point[0], point[1], point[2])));
}

int Workbench::selectPart(int part) {
  QString error;
  if (!findParts(&error) || part < 0 || part >= parts_.parts) return -1;
  selectedPart_ = part;
  const PartSummary summary = summarizeParts(partsMesh_, parts_)[selectedPart_];
  const QString about = QString("Part %1: %2 % of the surface, centre (%3, %4, %5).")
                            .arg(selectedPart_)
                            .arg(100.0 * summary.areaFraction, 0, 'f', 1)
                            .arg(summary.centroid.x(), 0, 'f', 3)
                            .arg(summary.centroid.y(), 0, 'f', 3)
                            .arg(summary.centroid.z(), 0, 'f', 3);
  timings_->setText(about);
  selectedPartSurface_ = toPolyData(partSurface(partsMesh_, parts_.facePart, selectedPart_));
  rebuildViews();
  if (partDialog_) partDialog_->setParts(parts_.parts, QString::fromStdString(parts_.source), selectedPart_, about);
  return selectedPart_;
}

void Workbench::showPartDialog() {
  if (!partDialog_) {
    partDialog_ = new PartEditDialog(this);
    connect(partDialog_, &PartEditDialog::mergeRequested, this,
            [this](int part, const PartPlacement& placement) { editPart(part, placement); });
    connect(partDialog_, &PartEditDialog::partChosen, this, [this](int part) { selectPart(part); });
  }
  QString error;
  if (findParts(&error))
    partDialog_->setParts(parts_.parts, QString::fromStdString(parts_.source), selectedPart_,
                          "Click on a part with the Select part tool.");
  else
    timings_->setText("edit a part: " + error);
  partDialog_->show();
  partDialog_->raise();
}

bool Workbench::editPart(int part, const PartPlacement& placement, QString* error) {
  QString why;
  if (!findParts(&why)) {
    if (error) *error = why;
    showError("Edit a part", why);
    return false;
  }
  if (!editedModels_) editedModels_ = std::make_unique<QTemporaryDir>();
  const QString path = editedModels_->filePath(QString("%1_part%2_%3.obj")
                                                   .arg(QFileInfo(shownMesh_).completeBaseName())
                                                   .arg(part)
                                                   .arg(++editedCount_));
  QApplication::setOverrideCursor(Qt::WaitCursor);
  statusBar()->showMessage(QString("merging part %1 back...").arg(part));
  try {
    const EditedModel edited = plush::editPart(partsMesh_, parts_.facePart, part, placement);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(QByteArray::fromStdString(labelledObjText(edited.mesh))) < 0)
      throw SolverFailure("cannot write " + path.toStdString());
  } catch (const std::exception& e) {
    QApplication::restoreOverrideCursor();
    why = QString("part %1: %2").arg(part).arg(e.what());
    if (error) *error = why;
    showError("Edit a part", why);
    return false;
  }
  QApplication::restoreOverrideCursor();
  const QString text = QString("Edit part %1").arg(part);
  undo_->push(new MeshChangeCommand(text, meshPath_, path, seamEdits_,
                                    [this](const QString& mesh, const std::vector<SeamEdit>& edits) {
                                      meshPath_ = mesh;
                                      seamEdits_ = edits;
                                      runNow();
                                    }));
  return true;
}

void Workbench::clickPiece(View view, const QPoint& at) {
  const QPoint pixel = devicePixel(view, at);
  const double x = pixel.x(), y = pixel.y();
  int piece = -1;
  if (picker_->Pick(x, y, 0, views_[view].renderer) && picker_->GetDataSet() && picker_->GetCellId() >= 0)
    if (vtkDataArray* ids = picker_->GetDataSet()->GetCellData()->GetArray("PieceId"))
      piece = static_cast<int>(ids->GetTuple1(picker_->GetCellId()));
  selectPiece(piece);
}

void Workbench::selectPiece(int piece) {
  if (piece == selectedPiece_) return;
  selectedPiece_ = piece;
  if (piece >= 0 && piece < static_cast<int>(shown_.pattern.pieces.size())) {
    const PatternPiece& p = shown_.pattern.pieces[piece];
    readout_->setText(QString("%1: %2 cm2, area change %3 %").arg(QString::fromStdString(p.id)).arg(p.areaMm2 / 100.0, 0, 'f', 1)
                          .arg(100.0 * p.areaChange, 0, 'f', 2));
  } else {
    readout_->clear();
  }
  rebuildViews();
}

QImage Workbench::viewImage(View view, int scale) {
  if (scale <= 1) {
    views_[view].window->Render();
    return views_[view].widget->grabFramebuffer();
  }
  // At a higher resolution: the view's renderer drawn off screen at `scale`
  // times the widget's size (same camera), then given back to the widget.
  const QSize size = views_[view].widget->size() * views_[view].widget->devicePixelRatioF();
  vtkRenderer* renderer = views_[view].renderer;
  views_[view].window->RemoveRenderer(renderer);
  vtkSmartPointer<vtkImageData> pixels = renderViewImage(renderer, size.width() * scale, size.height() * scale);
  int dims[3];
  pixels->GetDimensions(dims);
  const int components = pixels->GetNumberOfScalarComponents();
  QImage image(dims[0], dims[1], QImage::Format_RGB32);
  const auto* data = static_cast<const unsigned char*>(pixels->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows run from the bottom
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* p = data + components * (static_cast<std::size_t>(y) * dims[0] + x);
      image.setPixel(x, dims[1] - 1 - y, qRgb(p[0], p[1], p[2]));
    }
  views_[view].window->AddRenderer(renderer);
  views_[view].window->Render();
  return image;
}

QWidget* Workbench::viewWidget(View view) const { return views_[view].widget; }

QImage Workbench::allViewsImage(int scale) {
  QImage images[3] = {viewImage(FieldsView, scale), viewImage(SeamsView, scale), viewImage(PatternView, scale)};
  int width = 0, height = 0;
  for (const QImage& image : images) width += image.width(), height = std::max(height, image.height());
  QImage all(width, height, QImage::Format_RGB32);
  all.fill(Qt::white);
  QPainter painter(&all);
  int x = 0;
  for (const QImage& image : images) painter.drawImage(x, 0, image), x += image.width();
  return all;
}

bool Workbench::saveScreenshot(const QString& path, const QString& which, int scale) {
  const QImage image = which == "all"      ? allViewsImage(scale)
                       : which == "seams"   ? viewImage(SeamsView, scale)
                       : which == "pattern" ? viewImage(PatternView, scale)
                                            : viewImage(FieldsView, scale);
  return !image.isNull() && image.save(path);
}

QString Workbench::statusText() const { return timings_->text(); }
QString Workbench::readoutText() const { return readout_->text(); }

bool Workbench::hasUnsavedEdits() const { return meshPath_ != savedMesh_ || seamEdits_ != savedEdits_; }

void Workbench::markSaved() {
  savedMesh_ = meshPath_;
  savedEdits_ = seamEdits_;
  setWindowModified(false);
}

bool Workbench::saveProjectTo(const QString& path, QString* error) {
  // A model made by a part edit lives in this session's temporary folder:
  // the project names a copy beside it, which outlives the session.
  QString mesh = meshPath_;
  if (editedModels_ && QFileInfo(meshPath_).absolutePath() == QFileInfo(editedModels_->path()).absoluteFilePath()) {
    mesh = QFileInfo(path).absoluteDir().filePath(QFileInfo(meshPath_).fileName());
    QFile::remove(mesh);
    if (!QFile::copy(meshPath_, mesh)) {
      if (error) *error = "could not copy the edited model to " + mesh;
      return false;
    }
  }
  nlohmann::json project;
  project["mesh"] = QFileInfo(mesh).absoluteFilePath().toStdString();
  project["parameters"] = nlohmann::json::parse(parametersToJson(currentParameters()));
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly) || out.write(QByteArray::fromStdString(project.dump(2) + "\n")) < 0) {
    if (error) *error = "could not write " + path;
    return false;
  }
  projectPath_ = QFileInfo(path).absoluteFilePath();
  settings::setLastFolder(path);
  markSaved();
  return true;
}

bool Workbench::save() {
  QString path = projectPath_;
  if (path.isEmpty()) {
    const QString name = (meshPath_.isEmpty() ? QString("project") : QFileInfo(meshPath_).completeBaseName()) + ".plushlab.json";
    path = QFileDialog::getSaveFileName(this, "Save the project", QDir(settings::lastFolder()).filePath(name),
                                        "JSON (*.json)");
    if (path.isEmpty()) return false;
  }
  QString error;
  if (!saveProjectTo(path, &error)) {
    showError("Save project", error);
    return false;
  }
  timings_->setText("project saved to " + path);
  return true;
}

bool Workbench::chooseSaveAs() {
  if (meshPath_.isEmpty()) {
    showError("Save As", "open a mesh first");
    return false;
  }
  const QString folder = QFileDialog::getExistingDirectory(this, "Save the project and the pattern into",
                                                           settings::lastFolder());
  if (folder.isEmpty()) return false;
  QString error;
  if (!saveAs(folder, &error)) {
    showError("Save As", error);
    return false;
  }
  return true;
}

bool Workbench::saveAs(const QString& folder, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (meshPath_.isEmpty()) return fail("open a mesh first");
  if (!QDir().mkpath(folder)) return fail("could not make the folder " + folder);
  const QString project = QDir(folder).filePath(QFileInfo(meshPath_).completeBaseName() + ".plushlab.json");
  if (!saveProjectTo(project, error)) return false;
  // The pattern of what is shown; a run going is what Save As means, so its pattern.
  if (running_) {
    patternAfterRun_ = folder;
    timings_->setText("project saved to " + project + "; the pattern is written when the run ends");
  } else if (!shownMesh_.isEmpty()) {
    writePattern(folder, true);
  }
  return true;
}

bool Workbench::confirmDiscard() {
  if (!hasUnsavedEdits()) return true;
  QMessageBox box(QMessageBox::Question, "Unsaved edits",
                  "The seam edits (or the model edited by parts) are not in a project file yet.",
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("unsavedEdits");
  box.setWindowTitle("Unsaved edits");
  box.setInformativeText("Save them first?");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save: return save();
    case QMessageBox::Discard: return true;
    default: return false;
  }
}

void Workbench::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard()) return event->ignore();
  if (remembers_) saveSettings();
  event->accept();
}

void Workbench::restoreSettings(bool parameters) {
  remembers_ = true;
  settings::restoreWindow(*this);
  if (!parameters) return;
  if (const std::optional<Parameters> p = settings::savedParameters()) panel_->setParameters(*p);
}

void Workbench::saveSettings() {
  settings::saveWindow(*this);
  settings::saveParameters(panel_->parameters(), ParameterPanel::keys());
}

void Workbench::chooseProject() {
  if (!confirmDiscard()) return;
  const QString path = QFileDialog::getOpenFileName(this, "Load a project", settings::lastFolder(), "JSON (*.json)");
  settings::setLastFolder(path);
  if (!path.isEmpty()) loadProject(path);
}

bool Workbench::loadProject(const QString& path) {
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) {
    showError("Load project", "could not read " + path);
    return false;
  }
  try {
    const std::string text = in.readAll().toStdString();
    checkJsonDepth(text, path.toStdString(), "a project file");  // before parsing: memory by the level
    const nlohmann::json project = nlohmann::json::parse(text);
    const Parameters p = parametersFromJson(project.at("parameters").dump(), path.toStdString());
    panel_->setParameters(p);
    // The project's edits replace this session's; they cannot be undone one by one.
    meshPath_ = QString::fromStdString(project.at("mesh").get<std::string>());
    seamEdits_ = p.seamEdits;
    undo_->clear();
    projectPath_ = QFileInfo(path).absoluteFilePath();
    markSaved();
    runNow();
    return true;
  } catch (const std::exception& e) {
    showError("Load project", path + ": " + e.what());
    return false;
  }
}

void Workbench::exportPattern() {
  if (running_ || shownMesh_.isEmpty()) return showError("Export pattern", "run a pattern first");
  const QString dir = QFileDialog::getExistingDirectory(this, "Export the pattern into", settings::lastFolder());
  settings::setLastFolder(dir);
  if (!dir.isEmpty()) writePattern(dir, false);
}

void Workbench::writePattern(const QString& dir, bool forSaveAs) {
  // The runner's thread owns the pipeline: write there, between runs.
  ++patternWrites_;
  QMetaObject::invokeMethod(runner_, [this, dir, forSaveAs] {
    QString message;
    try {
      runner_->pipeline().writePattern(dir.toStdString(), runner_->pipeline().makePattern(), false);
    } catch (const std::exception& e) {
      message = e.what();
    }
    QMetaObject::invokeMethod(this, [this, dir, forSaveAs, message] {
      --patternWrites_;
      if (!message.isEmpty()) showError(forSaveAs ? "Save As" : "Export pattern", message);
      else timings_->setText((forSaveAs ? "project and pattern saved to " : "pattern written to ") + dir);
      if (forSaveAs) emit patternSaved(dir, message);
    });
  });
}

bool Workbench::exportReport(const QString& directory, QString* error) {
  if (!shown_.fields) {
    if (error) *error = "open a mesh and let it run first";
    return false;
  }
  try {
    // Drawn here from the copies shown, so the pipeline's thread keeps running.
    ReportRun run;
    run.parameters = shown_.parameters;
    run.fields = shown_.fields, run.edges = shown_.edges, run.skeleton = shown_.skeleton;
    run.extremePoints = shown_.extremePoints, run.pieces = shown_.pieces, run.seams = shown_.seams;
    run.pieces2d = shown_.pieces2d, run.lines = shown_.lines, run.texts = shown_.texts;
    run.pattern = &shown_.pattern;
    ReportBuilder report(directory.toStdString(), {600});
    report.addRun("", run);
    report.write(shown_.mesh.toStdString(), shown_.checkText, {});
    timings_->setText("report written to " + directory);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

void Workbench::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void Workbench::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile() && confirmDiscard()) openMesh(urls.front().toLocalFile());
}

}  // namespace plush
