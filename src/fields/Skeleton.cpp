#include "fields/Skeleton.h"

#include "fields/AxisAverage.h"
#include "fields/SkeletonLeaves.h"
#include "mesh/Normalize.h"

namespace plush {

SkeletonField computeSkeleton(const TriMesh& mesh, const SkeletonOptions& options) {
  const double diagonal = boundingBoxDiagonal(mesh);
  SkeletonField field;
  field.curve = computeCurveSkeleton(mesh);
  pruneSpurs(field.curve, mesh);
  extendLeavesToSurface(field.curve, mesh);
  field.bones = splitIntoBones(field.curve, options.boneTolerance * diagonal);

  std::vector<int> vertexBone(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v)
    vertexBone[v] = field.bones.nodeBone[field.curve.vertexNode[v]];
  field.weights = computeBoneWeights(mesh, vertexBone, static_cast<int>(field.bones.bones.size()),
                                     options.smoothing * diagonal);

  field.vertexAxis.resize(mesh.numVertices());
  field.vertexAgreement.resize(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v) {
    Eigen::Vector3d dirs[kBonesPerVertex];
    double ws[kBonesPerVertex];
    int count = 0;
    for (int k = 0; k < kBonesPerVertex; ++k) {
      const int b = field.weights.bone[v][k];
      if (b < 0) continue;
      dirs[count] = field.bones.bones[b].direction;
      ws[count++] = field.weights.weight[v][k];
    }
    const AxisAverage avg = averageAxis(dirs, ws, count);
    field.vertexAxis[v] = avg.axis;
    field.vertexAgreement[v] = avg.agreement;
  }
  return field;
}

}  // namespace plush
