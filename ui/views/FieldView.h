// FieldView: the render setup of a field on the mesh, with extreme points and
// skeleton overlaid. Shared by plushlab-render, the workbench and reports.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkScalarsToColors;

namespace plush {

/// The two bone fields of the skeleton's vertex weights (point arrays
/// BoneIds and BoneWeights, several bones per vertex): every vertex in the
/// colours of its bones, blended by weight, or the weight of one bone.
constexpr const char* kAllBonesField = "Bones";
constexpr const char* kBoneWeightField = "BoneWeight";

struct FieldViewOptions {
  // Point array to colour by (kAllBonesField and kBoneWeightField too);
  // empty: plain shading.
  std::string array;
  int bone = 0;                 // kBoneWeightField: this bone's weight, its line drawn thick
  bool clampOutliers = true;    // colour range from the 2nd to 98th percentile
  std::string title;            // scalar bar title; empty: the array name
  double meshOpacity = 1.0;     // below 1 shows the skeleton inside the mesh
  // Edge fields: when `mesh` is the edges (lines with cell data Wg, Ws, Wc,
  // W), this surface is drawn plain under them.
  vtkPolyData* underlay = nullptr;
};

/// Camera direction, as the axis the camera looks along ("x", "-y", ...) and
/// the axis that points up on screen. Empty: look along the mesh's thinnest
/// extent with its middle extent up.
struct CameraAxes {
  std::string look;
  std::string up;
};

/// The camera looking at a model that stands along `upAxis` ("+y", "-z",
/// "x", ...), from one `side`: "front" (along -z, or along +y when z is up),
/// "back", "left" or "right" (along the third axis).
CameraAxes sideView(const std::string& upAxis, const std::string& side);

/// Points the renderer's camera at its visible props from the given axes.
/// Throws std::invalid_argument for an axis that is not x, y, z, -x, -y, -z
/// or an up axis parallel to the look axis.
void setCameraAxes(vtkRenderer* renderer, const CameraAxes& axes);

/// The scalar bar every view uses: black text at fixed point sizes (a scaled
/// font is unreadable in a narrow view), five labels, at the right.
vtkSmartPointer<vtkScalarBarActor> makeScalarBar(vtkScalarsToColors* colours, const std::string& title);

/// A renderer showing `mesh` coloured by options.array, the extreme points
/// (may be null) as spheres (blue: protrusion minima, red: maxima) and the
/// skeleton bones (may be null) as lines, each in its bone's colour, with
/// the default camera of setCameraAxes.
vtkSmartPointer<vtkRenderer> makeFieldView(vtkPolyData* mesh, vtkPolyData* extremePoints,
                                           vtkPolyData* skeleton, const FieldViewOptions& options);

/// The bone that vertex `v` of `mesh` weighs most, or -1 without bone weights.
int strongestBone(vtkPolyData* mesh, long long v);

}  // namespace plush
