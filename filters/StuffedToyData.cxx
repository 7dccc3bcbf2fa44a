#include "StuffedToyData.h"

#include "PolyDataConversion.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPolyData.h>

namespace plush {
namespace {

template <typename Array, typename T>
void addCellArray(vtkPolyData* polyData, const char* name, const std::vector<T>& values) {
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) array->SetValue(static_cast<vtkIdType>(k), values[k]);
  polyData->GetCellData()->AddArray(array);
}

}  // namespace

vtkSmartPointer<vtkPolyData> stuffedToyPolyData(const StuffedToy& toy) {
  TriMesh mesh;
  mesh.positions = toy.stuffed;
  mesh.triangles = toy.surface.triangles;
  vtkSmartPointer<vtkPolyData> polyData = toPolyData(mesh);
  addPointArray(polyData, "Deviation", toy.deviationMm.data(), 1);
  addPointArray(polyData, "StrainAlong", toy.strainAlong.data(), 1);
  addPointArray(polyData, "StrainAcross", toy.strainAcross.data(), 1);
  std::vector<double> model;
  model.reserve(3 * toy.surface.positions.size());
  for (const auto& p : toy.surface.positions) model.insert(model.end(), {p.x(), p.y(), p.z()});
  addPointArray(polyData, "ModelPosition", model.data(), 3);
  addCellArray<vtkIntArray>(polyData, "PieceId", toy.surface.trianglePiece);
  addCellArray<vtkDoubleArray>(polyData, "StrainAlong", toy.triangleStrainAlong);
  addCellArray<vtkDoubleArray>(polyData, "StrainAcross", toy.triangleStrainAcross);
  return polyData;
}

vtkSmartPointer<vtkPolyData> sewnModelPolyData(const StuffedToy& toy) {
  TriMesh mesh;
  mesh.positions = toy.surface.positions;
  mesh.triangles = toy.surface.triangles;
  vtkSmartPointer<vtkPolyData> polyData = toPolyData(mesh);
  addCellArray<vtkIntArray>(polyData, "PieceId", toy.surface.trianglePiece);
  return polyData;
}

}  // namespace plush
