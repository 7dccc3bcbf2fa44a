// AboutText: what Help > About says: the version, the licence, the two
// papers the method follows (../shared/seeds/) and what it is built on.
#pragma once

#include <QString>

namespace plush {

/// "0.1.0": the project's version (CMake's PROJECT_VERSION), as --version prints it.
QString workbenchVersion();
/// Rich text for QMessageBox::about.
QString aboutText();

}  // namespace plush
