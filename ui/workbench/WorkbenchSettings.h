// WorkbenchSettings: what the workbench remembers between sessions, in
// QSettings("PlushLab", "workbench") (where the recent files have always
// been): the window's geometry and dock layout, the last folder a file
// dialog was in, the panel's parameters and the recent files. Only the
// panel's keys are kept: the rest (up axis, seam edits, template choices)
// belongs to one model or project, not to the next session.
#pragma once

#include "Parameters.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <vector>

class QMainWindow;

namespace plush {

namespace settings {

/// The folder of the last file or folder chosen (a folder is kept as is); empty: none yet.
QString lastFolder();
void setLastFolder(const QString& fileOrFolder);

/// Geometry and the docks' and tool bars' state (they need object names).
void saveWindow(const QMainWindow& window);
/// False when nothing was saved (the window keeps its size and layout).
bool restoreWindow(QMainWindow& window);

/// `p`'s values of `keys` (params.json names).
void saveParameters(const Parameters& p, const std::vector<std::string>& keys);
/// The saved values over the defaults; none when nothing was saved or it
/// no longer reads (a key renamed, a value out of range).
std::optional<Parameters> savedParameters();

/// Most recent first, at most eight, as absolute paths.
QStringList recentFiles();
void addRecentFile(const QString& path);

}  // namespace settings

}  // namespace plush
