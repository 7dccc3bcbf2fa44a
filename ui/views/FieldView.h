// FieldView: the render setup of a field on the mesh, with extreme points and
// skeleton overlaid. Shared by plushlab-render, the workbench and reports.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;
class vtkRenderer;

namespace plush {

struct FieldViewOptions {
  std::string array;            // point array to colour by; empty: plain shading
  bool clampOutliers = true;    // colour range from the 2nd to 98th percentile
  std::string title;            // scalar bar title; empty: the array name
};

/// A renderer showing `mesh` coloured by options.array, the extreme points
/// (may be null) as spheres (blue: protrusion minima, red: maxima) and the
/// skeleton bones (may be null) as lines. The camera looks at the mesh from
/// its front (-y towards +y, z up) so figures of one mesh compare.
vtkSmartPointer<vtkRenderer> makeFieldView(vtkPolyData* mesh, vtkPolyData* extremePoints,
                                           vtkPolyData* skeleton, const FieldViewOptions& options);

}  // namespace plush
