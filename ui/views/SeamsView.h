// SeamsView: the mesh coloured by piece with the seams as tubes coloured by
// kind (structural blue, segmentation green, texture orange, cut red, dart
// teal, locked by the user purple), and
// optionally the candidate seams as thin grey lines. Shared by the workbench
// and reports.
#pragma once

#include <vtkSmartPointer.h>

class vtkPolyData;
class vtkRenderer;

namespace plush {

struct SeamsViewOptions {
  bool showCandidates = false;
  double tubeRadius = 0.0;  // 0: 0.3 % of the mesh's bounding-box diagonal
  int highlightPiece = -1;  // drawn in its colour, the others paler; -1: none
  vtkPolyData* highlightSurface = nullptr;  // drawn in yellow over the pieces, all paler (a selected part); may be null
};

/// `pieces`: mesh with cell data PieceId; `seams` and `candidates` (may be
/// null): lines with cell data SeamType (bits 1 structural, 2 segmentation,
/// 4 texture, 8 cut, 16 locked) and, on the final seams, Dart.
vtkSmartPointer<vtkRenderer> makeSeamsView(vtkPolyData* pieces, vtkPolyData* seams, vtkPolyData* candidates,
                                           const SeamsViewOptions& options);

/// RGB of a seam kind bit set, as the tubes draw it (the strongest wins:
/// locked, texture, a dart, then segmentation, cut, structural).
void seamKindColour(int seamType, double rgb[3], bool dart = false);

/// RGB of piece `id` in the piece colour cycle shared by the 3D and 2D views.
void pieceColour(int id, double rgb[3]);

}  // namespace plush
