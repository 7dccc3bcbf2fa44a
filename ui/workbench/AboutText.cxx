#include "AboutText.h"

#include <QtGlobal>

#include <vtkVersion.h>

namespace plush {

QString workbenchVersion() { return PLUSH_VERSION; }

QString aboutText() {
  // The repository has no LICENSE file yet: say so rather than claim one.
  // When a licence is chosen, this line is the one to change.
  const QString licence =
      "PlushLab has no licence yet: none has been chosen (the repository has no LICENSE file). "
      "It is built on Qt (LGPL-3.0), VTK (BSD-3-Clause) and CGAL (GPL-3.0-or-later / LGPL-3.0-or-later by package).";
  return QString(
             "<h3>PlushLab workbench %1</h3>"
             "<p>Turns a closed triangle mesh of a toy into a plush sewing pattern: seams where a plush "
             "designer would put them, pieces that lie flat, sheets to print at 1:1.</p>"
             "<p><b>The method follows</b></p>"
             "<ul>"
             "<li>Appearance-aware Mesh Segmentation for Plush Fabrication, master's thesis, National "
             "Taiwan University, 2015: extreme points, edge weights, seam "
             "candidates, greedy seam removal, length-preserving flattening.</li>"
             "<li>A Data-driven Pattern Design Method for Watertight Plush Toy Models, Computer-Aided Design "
             "&amp; Applications, 2023, pages 28-43, doi:10.14733/cadaps.2023.28-43: parts, templates, mass-spring "
             "flattening, editing by parts.</li>"
             "</ul>"
             "<p><b>Licence.</b> %2</p>"
             "<p>Qt %3, VTK %4.</p>")
      .arg(workbenchVersion(), licence, QString(qVersion()), QString(vtkVersion::GetVTKVersion()));
}

}  // namespace plush
