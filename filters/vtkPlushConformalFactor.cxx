#include "vtkPlushConformalFactor.h"

#include "PolyDataConversion.h"
#include "fields/ConformalFactor.h"
#include "fields/ExtremePoints.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushConformalFactor);

vtkPlushConformalFactor::vtkPlushConformalFactor() { this->SetNumberOfOutputPorts(2); }

void vtkPlushConformalFactor::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxExtremePoints: " << this->MaxExtremePoints << "\n";
  os << indent << "MinMagnitude: " << this->MinMagnitude << "\n";
}

void vtkPlushConformalFactor::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::TriMesh mesh = plush::toTriMesh(input);
  const Eigen::VectorXd u = plush::computeConformalFactor(mesh);
  plush::ExtremePointOptions options;
  options.maxCount = this->MaxExtremePoints;
  options.minMagnitude = this->MinMagnitude;
  const auto extremes = plush::findExtremePoints(plush::buildTopology(mesh), u, options);

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);
  plush::addPointArray(output, "ConformalFactor", u.data(), 1);
  vtkNew<vtkIntArray> flag, kind;
  flag->SetName("ExtremePoint");
  kind->SetName("ExtremeKind");
  flag->SetNumberOfValues(mesh.numVertices());
  kind->SetNumberOfValues(mesh.numVertices());
  flag->Fill(0);
  kind->Fill(0);
  for (const auto& e : extremes) {
    flag->SetValue(e.vertex, 1);
    kind->SetValue(e.vertex, e.protrusion ? -1 : 1);
  }
  output->GetPointData()->AddArray(flag);
  output->GetPointData()->AddArray(kind);

  vtkPolyData* points = vtkPolyData::GetData(outputVector, 1);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> value;
  value->SetName("ConformalFactor");
  vtkNew<vtkIntArray> pointKind, meshVertex;
  pointKind->SetName("ExtremeKind");
  meshVertex->SetName("MeshVertex");
  for (const auto& e : extremes) {
    const vtkIdType id = pts->InsertNextPoint(mesh.positions[e.vertex].data());
    verts->InsertNextCell(1, &id);
    value->InsertNextValue(e.value);
    pointKind->InsertNextValue(e.protrusion ? -1 : 1);
    meshVertex->InsertNextValue(e.vertex);
  }
  points->Initialize();
  points->SetPoints(pts);
  points->SetVerts(verts);
  points->GetPointData()->AddArray(value);
  points->GetPointData()->AddArray(pointKind);
  points->GetPointData()->AddArray(meshVertex);
}
