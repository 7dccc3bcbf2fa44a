#include "vtkPlushSkeleton.h"

#include "PolyDataConversion.h"
#include "fields/Skeleton.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPlushSkeleton);

vtkPlushSkeleton::vtkPlushSkeleton() { this->SetNumberOfOutputPorts(2); }

void vtkPlushSkeleton::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoneTolerance: " << this->BoneTolerance << "\n";
  os << indent << "BoneSmoothing: " << this->BoneSmoothing << "\n";
}

void vtkPlushSkeleton::Execute(vtkPolyData* input, vtkInformationVector* outputVector) {
  const plush::TriMesh mesh = plush::toTriMesh(input);
  plush::SkeletonOptions options;
  options.boneTolerance = this->BoneTolerance;
  options.smoothing = this->BoneSmoothing;
  const plush::SkeletonField field = plush::computeSkeleton(mesh, options);
  const int n = mesh.numVertices();

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);
  vtkNew<vtkIntArray> ids;
  ids->SetName("BoneIds");
  ids->SetNumberOfComponents(plush::kBonesPerVertex);
  ids->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> weights;
  weights->SetName("BoneWeights");
  weights->SetNumberOfComponents(plush::kBonesPerVertex);
  weights->SetNumberOfTuples(n);
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < plush::kBonesPerVertex; ++k) {
      ids->SetTypedComponent(v, k, field.weights.bone[v][k]);
      weights->SetTypedComponent(v, k, field.weights.weight[v][k]);
    }
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->AddArray(weights);
  std::vector<double> axis(3 * n);
  for (int v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c) axis[3 * v + c] = field.vertexAxis[v][c];
  plush::addPointArray(output, "BoneDirection", axis.data(), 3);
  plush::addPointArray(output, "BoneAgreement", field.vertexAgreement.data(), 1);
  vtkNew<vtkDoubleArray> boneAxes;
  boneAxes->SetName("BoneAxes");
  boneAxes->SetNumberOfComponents(3);
  for (const auto& bone : field.bones.bones) boneAxes->InsertNextTuple(bone.direction.data());
  output->GetFieldData()->AddArray(boneAxes);

  vtkPolyData* bones = vtkPolyData::GetData(outputVector, 1);
  bones->Initialize();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : field.curve.nodes) pts->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> boneId;
  boneId->SetName("BoneId");
  for (std::size_t b = 0; b < field.bones.bones.size(); ++b) {
    const auto& nodes = field.bones.bones[b].nodes;
    lines->InsertNextCell(static_cast<vtkIdType>(nodes.size()));
    for (int node : nodes) lines->InsertCellPoint(node);
    boneId->InsertNextValue(static_cast<int>(b));
  }
  vtkNew<vtkIntArray> leaf;
  leaf->SetName("Leaf");
  leaf->SetNumberOfValues(pts->GetNumberOfPoints());
  leaf->Fill(0);
  for (int node : field.bones.leaves) leaf->SetValue(node, 1);
  bones->SetPoints(pts);
  bones->SetLines(lines);
  bones->GetCellData()->AddArray(boneId);
  bones->GetPointData()->AddArray(leaf);
}
