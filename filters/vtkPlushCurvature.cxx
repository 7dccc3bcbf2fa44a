#include "vtkPlushCurvature.h"

#include "PolyDataConversion.h"
#include "fields/Curvature.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushCurvature);

void vtkPlushCurvature::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::CurvatureField field = plush::computeCurvature(plush::toTriMesh(input));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);
  plush::addPointArray(output, "MeanCurvature", field.mean.data(), 1);
  plush::addPointArray(output, "GaussianCurvature", field.gaussian.data(), 1);
}
