// The workbench behaves as a desktop application does (issue 41): settings
// survive a restart, a parameter change is undone with its pattern, closing
// with unsaved seam edits asks first, Save As writes the project and the
// pattern, the View menu lists every dock, the seam tools have shortcuts
// named in their tooltips, Help > About names the version, licence and
// papers, and a run says how far it is. Each test keeps its settings in a
// folder of its own (see main), so ctest -j runs them side by side.
#include "AboutText.h"
#include "ParameterChangeCommand.h"
#include "ParameterPanel.h"
#include "PipelineRunner.h"
#include "RunProgress.h"
#include "SeamLines.h"
#include "StuffedToyDock.h"
#include "Workbench.h"
#include "WorkbenchSettings.h"
#include "pattern/PatternJson.h"

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <memory>
#include <set>

using plush::Workbench;

namespace {

const QString kSample = QString(PLUSH_SAMPLES_DIR) + "/triceratops.off";

// Answers the next modal message box with `button` once it is up (it is
// looked for every 10 ms, so nothing depends on how soon it comes) and
// keeps its text. The timer stops with the returned pointer.
std::unique_ptr<QTimer> answerNextMessageBox(QMessageBox::StandardButton button, QString* text) {
  auto timer = std::make_unique<QTimer>();
  timer->setInterval(10);
  QTimer* t = timer.get();
  QObject::connect(t, &QTimer::timeout, t, [t, button, text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    t->stop();
    *text = box->text() + "\n" + box->informativeText();
    if (QAbstractButton* b = box->button(button))
      b->click();
    else
      box->reject();
  });
  timer->start();
  return timer;
}

QAction* actionNamed(QWidget& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

// The pattern without what differs from run to run (timings) or says how it was made (the edits).
std::string patternText(const Workbench& w) {
  plush::Pattern p = w.shown().pattern;
  p.seconds.clear();
  p.seamEdits.clear();
  return plush::patternToJson(p);
}

nlohmann::json readJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return nullptr;
  return nlohmann::json::parse(file.readAll().toStdString());
}

}  // namespace

class ConventionsTest : public QObject {
  Q_OBJECT
 private:
  bool haveSample() const { return QFile::exists(kSample); }
  static bool waitForRun(Workbench& w, QSignalSpy& done) { return done.wait(120000); }
  void openAndWait(Workbench& w, const QString& path) {
    QSignalSpy done(&w, &Workbench::runFinished);
    w.openMesh(path);
    QVERIFY2(waitForRun(w, done), qPrintable(w.statusText()));
  }

 private slots:
  // What one session sets, the next starts with: the window's size, which
  // docks are shown, the last folder and the panel's parameters (but not
  // what belongs to one model, such as its up axis).
  void settingsRoundTrip() {
    QTemporaryDir folder;
    plush::Parameters set;
    QSize size;
    {
      Workbench w;
      w.restoreSettings();  // nothing saved yet: the defaults
      QCOMPARE(w.panel()->parameters().alpha, plush::Parameters{}.alpha);
      set = w.panel()->parameters();
      set.alpha = 0.7;
      set.gamma = 1.3;
      set.sizeMm = 250;
      set.method = plush::SeamMethod::Template;
      set.upAxis = "+z";  // one model's, not the next session's
      w.panel()->setParameters(set);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.stuffedToyDock()->show();
      w.findChild<QDockWidget*>("parameters")->hide();
      w.resize(1270, 810);  // not the default 1500 x 700
      QVERIFY(QTest::qWaitFor([&] { return w.size() == QSize(1270, 810); }));
      size = w.size();
      plush::settings::setLastFolder(folder.path());
      QVERIFY(w.close());
    }
    Workbench w;
    w.restoreSettings();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.size(), size);
    QVERIFY(w.stuffedToyDock()->isVisible());
    QVERIFY(!w.findChild<QDockWidget*>("parameters")->isVisible());
    QCOMPARE(plush::settings::lastFolder(), QFileInfo(folder.path()).absoluteFilePath());
    const plush::Parameters got = w.panel()->parameters();
    QCOMPARE(got.alpha, 0.7);
    QCOMPARE(got.gamma, 1.3);
    QCOMPARE(got.sizeMm, 250.0);
    QCOMPARE(int(got.method), int(plush::SeamMethod::Template));
    QCOMPARE(QString::fromStdString(got.upAxis), QString::fromStdString(plush::Parameters{}.upAxis));
    // A window that did not restore them (a script, a test) leaves them be.
    {
      Workbench script;
      plush::Parameters p = script.panel()->parameters();
      p.alpha = 1.9;
      script.panel()->setParameters(p);
      script.show();
      QVERIFY(script.close());
    }
    QCOMPARE(plush::settings::savedParameters()->alpha, 0.7);
    // Saved values that no longer read (a key since renamed) give the defaults, not a failed start.
    QSettings("PlushLab", "workbench").setValue("parameters", R"({"alpha_exponent": 0.7})");
    QVERIFY(!plush::settings::savedParameters().has_value());
  }

  // Help > About: the version, the licence and both papers the method follows.
  void helpAboutNamesVersionLicenceAndSeeds() {
    Workbench w;
    w.show();
    QAction* about = actionNamed(w, "&About PlushLab");
    QVERIFY(about);
    QString text;
    const auto answer = answerNextMessageBox(QMessageBox::Ok, &text);
    about->trigger();  // returns when the box is answered
    QVERIFY2(text.contains("PlushLab workbench " + plush::workbenchVersion()), qPrintable(text));
    QCOMPARE(plush::workbenchVersion(), QString(PLUSH_VERSION));
    QVERIFY(text.contains("Licence"));
    QVERIFY(text.contains("Appearance-aware Mesh Segmentation for Plush Fabrication"));
    QVERIFY(text.contains("A Data-driven Pattern Design Method for Watertight Plush Toy Models"));
    QVERIFY(text.contains("10.14733/cadaps.2023.28-43"));
  }

  // View lists every dock (and tool bar) by its toggle action, which shows and hides it.
  void viewMenuHasAnActionPerDock() {
    Workbench w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* view = w.findChild<QMenu*>("viewMenu");
    QVERIFY(view);
    const QList<QAction*> listed = view->actions();
    const QList<QDockWidget*> docks = w.findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly);
    QCOMPARE(docks.size(), 2);
    for (QDockWidget* dock : docks) QVERIFY2(listed.contains(dock->toggleViewAction()), qPrintable(dock->windowTitle()));
    for (QToolBar* bar : w.findChildren<QToolBar*>()) QVERIFY(listed.contains(bar->toggleViewAction()));
    QVERIFY(!w.stuffedToyDock()->isVisible());
    w.stuffedToyDock()->toggleViewAction()->trigger();
    QVERIFY(w.stuffedToyDock()->isVisible());
  }

  // Each seam tool has a key of its own, named in its tooltip; the key picks
  // the tool, except while a spin box is being typed into.
  void seamToolsHaveShortcutsInTheirTooltips() {
    Workbench w;
    w.show();
    // Shortcuts go to the active window (Xvfb has no window manager to make it so).
    QApplication::setActiveWindow(&w);
    QCOMPARE(QApplication::activeWindow(), &w);
    std::set<QString> keys;
    for (const char* name : {"Select piece", "Remove seam", "Restore candidate", "Lock seam", "Select part"}) {
      QAction* tool = actionNamed(w, name);
      QVERIFY2(tool, name);
      const QString key = tool->shortcut().toString(QKeySequence::NativeText);
      QVERIFY2(!key.isEmpty(), name);
      keys.insert(key);
      QVERIFY2(tool->toolTip().startsWith(QString("%1 (%2)").arg(name, key)), qPrintable(tool->toolTip()));
    }
    QCOMPARE(keys.size(), std::size_t{5});
    QAction* lock = actionNamed(w, "Lock seam");
    QAction* select = actionNamed(w, "Select piece");
    QVERIFY(select->isChecked());
    QWidget* seams = w.viewWidget(Workbench::SeamsView);
    seams->setFocus();
    QTest::keyClick(seams, Qt::Key_L);
    QVERIFY(lock->isChecked());
    QTest::keyClick(seams, Qt::Key_S);
    QVERIFY(select->isChecked());
    w.panel()->alphaBox()->setFocus();
    QTest::keyClick(w.panel()->alphaBox(), Qt::Key_L);
    QVERIFY(select->isChecked());
  }

  // RunProgress on the pipeline's shape: a change of the edge weights runs
  // them and the four seam stages, so the first of them ends at 20 %; an
  // unrelated stage that starts later adds to the stages ahead, and the
  // fraction never goes back.
  void runProgressCountsTheStagesDownstream() {
    // prepare, curvature, conformal factor, skeleton, edge weights, candidates, removal, flatten, layout.
    plush::RunProgress progress({{}, {0}, {1}, {0}, {2, 3}, {4, 4, 2}, {5, 5, 2}, {6, 6, 2}, {7}});
    QCOMPARE(progress.fraction(), -1.0);
    progress.stageStarted(4);
    QCOMPARE(progress.stagesAhead(), 5);
    QCOMPARE(progress.fraction(), 0.0);
    progress.stageEnded(4);
    QCOMPARE(progress.fraction(), 0.2);
    progress.stageStarted(5);
    progress.stageProgress(5, 0.5);  // a stage that can tell
    QCOMPARE(progress.fraction(), 0.3);
    for (int stage : {5, 6, 7, 8}) progress.stageStarted(stage), progress.stageEnded(stage);
    QCOMPARE(progress.fraction(), 1.0);
    QCOMPARE(progress.stagesEnded(), 5);
    // The conformal factor and the skeleton: the skeleton is not downstream of the other.
    progress.reset();
    progress.stageStarted(2);
    QCOMPARE(progress.stagesAhead(), 6);
    progress.stageEnded(2);
    const double before = progress.fraction();
    QCOMPARE(before, 1.0 / 6);
    progress.stageStarted(3);
    QCOMPARE(progress.stagesAhead(), 7);
    QCOMPARE(progress.fraction(), before);  // 1/7 would go back
    progress.stageEnded(3);
    QCOMPARE(progress.fraction(), 2.0 / 7);
  }

  // The runner's progress over a real run: every stage the first time, the
  // edge weights and the seam stages after a change of alpha; up to 100 %.
  void progressReachesAHundredPercentOverTheStagesThatRun() {
    if (!haveSample()) QSKIP("samples missing: run ./run.sh samples");
    Workbench w;
    w.show();
    auto check = [&](QSignalSpy& spy, int ahead) {
      QVERIFY(!spy.isEmpty());
      double last = -1;
      for (const QList<QVariant>& report : spy) {
        QVERIFY(report.at(1).toDouble() >= last);
        last = report.at(1).toDouble();
      }
      QCOMPARE(last, 1.0);
      QCOMPARE(spy.back().at(2).toInt(), ahead);
      QCOMPARE(spy.back().at(3).toInt(), ahead);
    };
    QSignalSpy first(w.runner(), &plush::PipelineRunner::progressed);
    openAndWait(w, kSample);
    check(first, 9);
    QSignalSpy second(w.runner(), &plush::PipelineRunner::progressed);
    QSignalSpy done(&w, &Workbench::runFinished);
    w.panel()->alphaBox()->setValue(w.panel()->alphaBox()->value() + 0.2);
    QVERIFY(waitForRun(w, done));
    check(second, 5);
  }

  // A parameter change is a step on the undo stack: Ctrl+Z shows the value
  // before and runs again, giving the pattern before; redo gives the new one.
  void undoOfAParameterChangeRestoresTheValueAndThePattern() {
    if (!haveSample()) QSKIP("samples missing: run ./run.sh samples");
    Workbench w;
    w.show();
    openAndWait(w, kSample);
    const double alpha = w.panel()->alphaBox()->value();
    const std::string before = patternText(w);
    QSignalSpy done(&w, &Workbench::runFinished);
    w.panel()->alphaBox()->setValue(1.5);  // as a person would: the panel starts the run
    QVERIFY(waitForRun(w, done));
    QCOMPARE(w.undoStack()->count(), 1);
    QCOMPARE(w.undoStack()->undoText(), QString("alpha %1 \u2192 1.5").arg(alpha));
    const std::string changed = patternText(w);
    QVERIFY(changed != before);
    QAction* undo = actionNamed(w, QString("&Undo alpha %1 \u2192 1.5").arg(alpha));
    QVERIFY(undo);
    undo->trigger();
    QVERIFY(waitForRun(w, done));
    QCOMPARE(w.panel()->alphaBox()->value(), alpha);
    QCOMPARE(w.shown().parameters.alpha, alpha);
    QVERIFY(patternText(w) == before);
    w.undoStack()->redo();
    QVERIFY(waitForRun(w, done));
    QCOMPARE(w.panel()->alphaBox()->value(), 1.5);
    QVERIFY(patternText(w) == changed);
  }

  // Closing with a seam edit no project holds asks first: Cancel keeps the
  // window; after Save As, nothing is asked until the next edit; then Save
  // writes the edits into that project; Discard closes without.
  void closeWithUnsavedEditsAsksSaveDiscardOrCancel() {
    if (!haveSample()) QSKIP("samples missing: run ./run.sh samples");
    QTemporaryDir dir;
    Workbench w;
    w.show();
    openAndWait(w, kSample);
    QVERIFY(!w.hasUnsavedEdits());
    QSignalSpy done(&w, &Workbench::runFinished);
    const std::array<double, 3> candidate = plush::testing::removedCandidatePoint(w.shown().candidates, w.shown().seams);
    w.editSeam(plush::SeamEdit::Action::Restore, candidate);
    QVERIFY(waitForRun(w, done));
    QCOMPARE(w.seamEdits().size(), std::size_t{1});
    QVERIFY(w.hasUnsavedEdits());
    QVERIFY(w.isWindowModified());

    QString asked;
    {
      const auto answer = answerNextMessageBox(QMessageBox::Cancel, &asked);
      QVERIFY(!w.close());
    }
    QVERIFY2(asked.contains("seam edits"), qPrintable(asked));
    QVERIFY(w.isVisible());
    QCOMPARE(w.seamEdits().size(), std::size_t{1});

    // Save As: the project and the pattern files in one folder.
    QSignalSpy saved(&w, &Workbench::patternSaved);
    QString error;
    QVERIFY2(w.saveAs(dir.path(), &error), qPrintable(error));
    QVERIFY(saved.wait(60000));
    QCOMPARE(saved.front().at(1).toString(), QString());
    const QString project = dir.filePath("triceratops.plushlab.json");
    QCOMPARE(w.projectPath(), project);
    for (const char* file : {"pattern.json", "pattern.svg", "pattern.pdf", "pattern.dxf"})
      QVERIFY2(QFile::exists(dir.filePath(file)), file);
    QVERIFY(!w.hasUnsavedEdits());
    QVERIFY(!w.isWindowModified());
    nlohmann::json json = readJson(project);
    QCOMPARE(QString::fromStdString(json["mesh"].get<std::string>()), QFileInfo(kSample).absoluteFilePath());
    QCOMPARE(json["parameters"]["seam_edits"].size(), std::size_t{1});

    // A second edit, then close: Save writes it into the same project without a dialog.
    const std::array<double, 3> seam = plush::testing::seamPointFarFrom(w.shown().seams, candidate);
    w.editSeam(plush::SeamEdit::Action::Lock, seam);
    QVERIFY(waitForRun(w, done));
    if (w.running()) QVERIFY(waitForRun(w, done));  // a refused edit runs again without it
    const std::size_t edits = w.seamEdits().size();
    if (edits == 1) QSKIP("the lock was refused: nothing unsaved to test Save with");
    QVERIFY(w.hasUnsavedEdits());
    asked.clear();
    {
      const auto answer = answerNextMessageBox(QMessageBox::Save, &asked);
      QVERIFY(w.close());
    }
    QVERIFY(!asked.isEmpty());
    json = readJson(project);
    QCOMPARE(json["parameters"]["seam_edits"].size(), edits);

    // Discard: another window with an edit not yet run.
    Workbench other;
    other.show();
    other.openMesh(kSample);
    other.editSeam(plush::SeamEdit::Action::Lock, seam);
    QVERIFY(other.hasUnsavedEdits());
    asked.clear();
    {
      const auto answer = answerNextMessageBox(QMessageBox::Discard, &asked);
      QVERIFY(other.close());
    }
    QVERIFY(!asked.isEmpty());
    QCOMPARE(readJson(project)["parameters"]["seam_edits"].size(), edits);
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QStandardPaths::setTestModeEnabled(true);
  // The settings of this process alone: tests run side by side (ctest -j)
  // and one's saved window or parameters must not be another's start.
  QTemporaryDir settings;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
  QApplication app(argc, argv);
  ConventionsTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_conventions.moc"
