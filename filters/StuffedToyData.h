// The stuffed toy (simulate/Simulate.h) as VTK data, for stuffed.vtp and the
// views: the equilibrium surface set onto the model by the best rigid fit.
#pragma once

#include "simulate/Simulate.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace plush {

/// Points: the stuffed toy, mm. Point arrays Deviation (mm, to the same
/// point of the model), StrainAlong and StrainAcross (engineering strain
/// along and across the grain, the mean of the point's triangles),
/// ModelPosition (the model's point, mm); cell arrays PieceId (index into
/// pattern.json's pieces), StrainAlong and StrainAcross.
vtkSmartPointer<vtkPolyData> stuffedToyPolyData(const StuffedToy& toy);

/// The model the toy was sewn on (the pieces' vertices_3d, mm), with the
/// cell array PieceId: the surface the stuffed toy is compared with.
vtkSmartPointer<vtkPolyData> sewnModelPolyData(const StuffedToy& toy);

}  // namespace plush
