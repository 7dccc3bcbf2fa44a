#include "vtkPlushEdgeWeights.h"

#include "PolyDataConversion.h"
#include "fields/EdgeWeights.h"
#include "mesh/Errors.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushEdgeWeights);

vtkPlushEdgeWeights::vtkPlushEdgeWeights() {
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

void vtkPlushEdgeWeights::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "Gamma: " << this->Gamma << "\n";
}

void vtkPlushEdgeWeights::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const char* stage = "vtkPlushEdgeWeights";
  const plush::TriMesh mesh = plush::toTriMesh(input);
  const int n = mesh.numVertices();
  vtkPolyData* skeleton = this->GetInputPolyData(1);
  if (!skeleton || skeleton->GetNumberOfPoints() != n)
    throw plush::SolverFailure(std::string(stage) + ": input 1 must be the skeleton stage's mesh");
  vtkDataArray* mean = plush::requirePointArray(input, "MeanCurvature", stage);
  vtkDataArray* ids = plush::requirePointArray(skeleton, "BoneIds", stage);
  vtkDataArray* ws = plush::requirePointArray(skeleton, "BoneWeights", stage);
  vtkDataArray* axes = skeleton->GetFieldData()->GetArray("BoneAxes");
  if (!axes) throw plush::SolverFailure(std::string(stage) + ": the input has no field array BoneAxes");

  Eigen::VectorXd h(n);
  plush::VertexBoneWeights weights;
  weights.bone.resize(n);
  weights.weight.resize(n);
  for (int v = 0; v < n; ++v) {
    h[v] = mean->GetComponent(v, 0);
    for (int k = 0; k < plush::kBonesPerVertex; ++k) {
      weights.bone[v][k] = static_cast<int>(ids->GetComponent(v, k));
      weights.weight[v][k] = ws->GetComponent(v, k);
      if (weights.bone[v][k] >= axes->GetNumberOfTuples())
        throw plush::SolverFailure(std::string(stage) + ": BoneIds refers to a bone missing from BoneAxes");
    }
  }
  std::vector<Eigen::Vector3d> boneAxes(axes->GetNumberOfTuples());
  for (vtkIdType b = 0; b < axes->GetNumberOfTuples(); ++b)
    boneAxes[b] = Eigen::Vector3d(axes->GetComponent(b, 0), axes->GetComponent(b, 1), axes->GetComponent(b, 2));

  const plush::MeshTopology topo = plush::buildTopology(mesh);
  const plush::EdgeWeightField field =
      plush::computeEdgeWeights(mesh, topo, h, boneAxes, weights, {this->Alpha, this->Beta, this->Gamma});

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);
  for (const char* name : {"BoneIds", "BoneWeights", "BoneDirection", "BoneAgreement"})
    if (vtkDataArray* a = skeleton->GetPointData()->GetArray(name)) output->GetPointData()->AddArray(a);
  output->GetFieldData()->AddArray(axes);
  plush::addPointArray(output, "SeamCost", field.vertexSeamCost.data(), 1);

  vtkPolyData* edges = vtkPolyData::GetData(outputVector, 1);
  edges->Initialize();
  edges->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(topo.numEdges(), 2 * topo.numEdges());
  for (const auto& e : topo.edges) {
    const vtkIdType pair[2] = {e[0], e[1]};
    lines->InsertNextCell(2, pair);
  }
  edges->SetLines(lines);
  auto addCellArray = [&](const char* name, const Eigen::VectorXd& values) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(values.size());
    std::copy(values.data(), values.data() + values.size(), a->GetPointer(0));
    edges->GetCellData()->AddArray(a);
  };
  addCellArray("Wg", field.wg);
  addCellArray("Ws", field.ws);
  addCellArray("Wc", field.wc);
  addCellArray("W", field.w);
}
