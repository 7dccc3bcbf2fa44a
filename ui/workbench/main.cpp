// plushlab-workbench: the Qt workbench. With --screenshot it opens the mesh,
// runs, saves the screenshot and quits, so screenshots need nobody at the screen.
// A session at the screen starts with the window, docks and parameters of
// the last one; a screenshot run ignores them, so it draws the same every time.
#include "ParameterPanel.h"
#include "Workbench.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

// The command line; described once, for the help printed with or without a display.
struct Options {
  const QCommandLineOption shot{"screenshot", "save a screenshot to FILE and quit", "FILE"};
  const QCommandLineOption view{"view", "fields, seams, pattern or all (default all)", "VIEW", "all"};
  const QCommandLineOption field{"field", "field on the mesh: SeamCost, MeanCurvature, GaussianCurvature, ConformalFactor",
                                 "NAME"};
  const QCommandLineOption alpha{"alpha", "alpha", "A"}, beta{"beta", "beta", "B"}, gamma{"gamma", "gamma", "C"};
  const QCommandLineOption project{"project", "open a saved project (mesh, parameters, seam edits) instead of MESH",
                                   "FILE"};
  const QCommandLineOption scale{"scale", "screenshot resolution: times the views' size (1 to 4)", "N", "1"};
  const QCommandLineOption candidates{"candidates", "show the candidate seams in the seams view"};
  const QCommandLineOption width{"width", "window width in pixels", "W", "1500"};
  const QCommandLineOption height{"height", "window height", "H", "700"};

  void describe(QCommandLineParser& args) const {
    args.setApplicationDescription("PlushLab workbench: weight fields, seams and the pattern side by side");
    args.addHelpOption();
    args.addVersionOption();
    args.addPositionalArgument("MESH", "mesh to open (OBJ, OFF, PLY, STL, VTP)");
    args.addOptions({shot, view, field, alpha, beta, gamma, project, candidates, scale, width, height});
  }
};

// --help and --version answer without a display (a QApplication needs one).
bool asksOnlyForText(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o;
  if (asksOnlyForText(argc, argv)) {
    QCoreApplication text(argc, argv);
    QCoreApplication::setApplicationName("plushlab-workbench");
    QCoreApplication::setApplicationVersion(PLUSH_VERSION);
    QCommandLineParser args;
    o.describe(args);
    args.process(text);  // prints and exits
    return 0;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());  // before QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName("plushlab-workbench");
  QApplication::setApplicationVersion(PLUSH_VERSION);
  QCommandLineParser args;
  o.describe(args);
  args.process(app);
  const QCommandLineOption &shot = o.shot, &view = o.view, &field = o.field, &alpha = o.alpha, &beta = o.beta,
                           &gamma = o.gamma, &project = o.project, &scale = o.scale, &candidates = o.candidates,
                           &width = o.width, &height = o.height;

  plush::Workbench window;
  const bool scripted = args.isSet(shot);
  if (!scripted) window.restoreSettings(!args.isSet(project));  // a project's parameters are its own
  if (scripted || args.isSet(width) || args.isSet(height))
    window.resize(args.value(width).toInt(), args.value(height).toInt());
  plush::Parameters p = window.panel()->parameters();
  if (args.isSet(alpha)) p.alpha = args.value(alpha).toDouble();
  if (args.isSet(beta)) p.beta = args.value(beta).toDouble();
  if (args.isSet(gamma)) p.gamma = args.value(gamma).toDouble();
  window.panel()->setParameters(p);
  if (args.isSet(field)) window.setField(args.value(field));
  window.show();
  const QStringList meshes = args.positionalArguments();
  if (args.isSet(candidates)) window.showCandidates(true);
  if (args.isSet(shot)) {
    if (meshes.isEmpty() && !args.isSet(project)) {
      std::fprintf(stderr, "plushlab-workbench: --screenshot needs a MESH or a --project\n");
      return 2;
    }
    QObject::connect(&window, &plush::Workbench::runFinished, &app, [&] {
      // After the views' first paint.
      QTimer::singleShot(300, &app, [&] {
        const bool ok = window.saveScreenshot(args.value(shot), args.value(view), std::clamp(args.value(scale).toInt(), 1, 4));
        if (!ok) std::fprintf(stderr, "plushlab-workbench: could not write %s\n", qPrintable(args.value(shot)));
        app.exit(ok ? 0 : 3);
      });
    });
    QObject::connect(&window, &plush::Workbench::runFailed, &app, [&](const QString& message) {
      std::fprintf(stderr, "plushlab-workbench: %s\n", qPrintable(message));
      app.exit(1);
    });
  }
  if (args.isSet(project)) {
    // A project's parameters are its own; --alpha and the like are for a MESH.
    if (!window.loadProject(args.value(project))) {
      std::fprintf(stderr, "plushlab-workbench: cannot load the project %s\n", qPrintable(args.value(project)));
      if (args.isSet(shot)) return 1;
    }
  } else if (!meshes.isEmpty()) {
    window.openMesh(meshes.front());
  }
  return app.exec();
}
