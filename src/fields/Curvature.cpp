#include "fields/Curvature.h"

#include "fields/Laplacian.h"

namespace plush {

CurvatureField computeCurvature(const TriMesh& mesh) {
  const int n = mesh.numVertices();
  const SparseMatrix c = cotanStiffness(mesh);
  const Eigen::VectorXd area = vertexAreas(mesh);
  const Eigen::VectorXd deficit = angleDeficits(mesh);
  const std::vector<Eigen::Vector3d> normal = vertexNormals(mesh);

  Eigen::MatrixX3d x(n, 3);
  for (int v = 0; v < n; ++v) x.row(v) = mesh.positions[v].transpose();
  const Eigen::MatrixX3d cx = c * x;  // = 2 H n A per vertex

  CurvatureField field;
  field.mean.resize(n);
  field.gaussian.resize(n);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d hn = cx.row(v).transpose();
    const double a = area[v] > 0 ? area[v] : 1.0;
    const double sign = hn.dot(normal[v]) >= 0 ? 1.0 : -1.0;
    field.mean[v] = sign * hn.norm() / (2.0 * a);
    field.gaussian[v] = deficit[v] / a;
  }
  return field;
}

}  // namespace plush
