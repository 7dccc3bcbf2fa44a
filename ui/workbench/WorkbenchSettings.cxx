#include "WorkbenchSettings.h"

#include <QFileInfo>
#include <QMainWindow>
#include <QSettings>

#include <nlohmann/json.hpp>

#include <exception>

namespace plush::settings {
namespace {

// The organisation and application the recent files were kept under first.
QSettings store() { return QSettings("PlushLab", "workbench"); }

// Bump when the saved dock layout no longer fits the window's docks.
constexpr int kStateVersion = 1;

}  // namespace

QString lastFolder() { return store().value("lastFolder").toString(); }

void setLastFolder(const QString& fileOrFolder) {
  if (fileOrFolder.isEmpty()) return;
  const QFileInfo info(fileOrFolder);
  store().setValue("lastFolder", info.isDir() ? info.absoluteFilePath() : info.absolutePath());
}

void saveWindow(const QMainWindow& window) {
  QSettings s = store();
  s.setValue("window/geometry", window.saveGeometry());
  s.setValue("window/state", window.saveState(kStateVersion));
}

bool restoreWindow(QMainWindow& window) {
  QSettings s = store();
  const bool geometry = window.restoreGeometry(s.value("window/geometry").toByteArray());
  const bool state = window.restoreState(s.value("window/state").toByteArray(), kStateVersion);
  return geometry || state;
}

void saveParameters(const Parameters& p, const std::vector<std::string>& keys) {
  const nlohmann::json all = nlohmann::json::parse(parametersToJson(p));
  nlohmann::json kept = nlohmann::json::object();
  for (const std::string& key : keys)
    if (all.contains(key)) kept[key] = all[key];
  store().setValue("parameters", QString::fromStdString(kept.dump()));
}

std::optional<Parameters> savedParameters() {
  const QString text = store().value("parameters").toString();
  if (text.isEmpty()) return std::nullopt;
  try {
    return parametersFromJson(text.toStdString(), "the workbench's settings");
  } catch (const std::exception&) {
    return std::nullopt;  // the defaults, rather than a start that fails
  }
}

QStringList recentFiles() { return store().value("recent").toStringList(); }

void addRecentFile(const QString& path) {
  QSettings s = store();
  QStringList recent = s.value("recent").toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > 8) recent.removeLast();
  s.setValue("recent", recent);
}

}  // namespace plush::settings
