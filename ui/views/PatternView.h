// PatternView: the flat pieces as nested on the fabric, coloured by piece or
// by area distortion, with their cut, sew, notch, grain and internal lines
// and their labels. Shared by the workbench and reports.
#pragma once

#include <vtkSmartPointer.h>

class vtkPolyData;
class vtkRenderer;

namespace plush {

struct PatternViewOptions {
  bool byDistortion = false;   // colour by AreaDistortion (a2D / a3D per triangle) with a scalar bar
  bool labels = true;           // piece names
  bool seamLabels = false;      // and every seam side's name
  int highlightPiece = -1;     // drawn brighter, the others paler; -1: none
};

/// `pieces`: triangles with cell data PieceId and AreaDistortion (mm, z = 0);
/// `lines`: cell data LineKind (0 cut, 1 sew, 2 notch, 3 grain, 4 internal);
/// `texts` (may be null): vertices with point data Label.
vtkSmartPointer<vtkRenderer> makePatternView(vtkPolyData* pieces, vtkPolyData* lines, vtkPolyData* texts,
                                             const PatternViewOptions& options);

}  // namespace plush
