// vtkPolyData <-> plush::TriMesh, and the array helpers the filters share.
#pragma once

#include "mesh/TriMesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataArray;
class vtkPolyData;

namespace plush {

/// Points and triangles (polygons are fanned; other cells are ignored).
/// Cell arrays SourceFace and FaceLabel and point array SourceVertex are read
/// when present.
TriMesh toTriMesh(vtkPolyData* polyData);

/// Points, one triangle cell per triangle, and the source/label arrays that are filled.
vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh);

/// Adds (or replaces) a point array of `components` doubles per point.
void addPointArray(vtkPolyData* polyData, const std::string& name, const double* values,
                   int components);

/// The named array of the point data, or a clear SolverFailure when an
/// upstream stage did not provide it.
vtkDataArray* requirePointArray(vtkPolyData* polyData, const std::string& name,
                                const std::string& stage);

}  // namespace plush
