// Curvature on the icosphere: H = 1/r everywhere, total K = 4 pi.
#include "Shapes.h"
#include "fields/Curvature.h"
#include "fields/Laplacian.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace plush;

class IcosphereCurvature : public ::testing::TestWithParam<int> {};

TEST_P(IcosphereCurvature, TotalGaussianCurvatureIsFourPi) {
  const double r = 2.5;
  const TriMesh sphere = shapes::icosphere(GetParam(), r);
  const CurvatureField k = computeCurvature(sphere);
  const Eigen::VectorXd area = vertexAreas(sphere);
  EXPECT_NEAR(k.gaussian.dot(area), 4.0 * M_PI, 1e-9);
  EXPECT_NEAR(area.sum(), 4.0 * M_PI * r * r, 0.02 * 4.0 * M_PI * r * r);
}

TEST_P(IcosphereCurvature, MeanCurvatureIsPositiveOneOverRadius) {
  const double r = 2.5;
  const TriMesh sphere = shapes::icosphere(GetParam(), r);
  const CurvatureField k = computeCurvature(sphere);
  // The error shrinks with resolution: 2 % is the bar at >= 10k vertices (level 5).
  const double tolerance = GetParam() >= 5 ? 0.02 : 0.1;
  for (int v = 0; v < sphere.numVertices(); ++v)
    ASSERT_NEAR(k.mean[v] * r, 1.0, tolerance) << "vertex " << v;
}

INSTANTIATE_TEST_SUITE_P(Levels, IcosphereCurvature, ::testing::Values(3, 4, 5));

TEST(Curvature, TenThousandVertexSphereIsTheFinestLevel) {
  EXPECT_GE(shapes::icosphere(5).numVertices(), 10000);
}

TEST(Curvature, InsideOutSphereHasNegativeMeanCurvature) {
  TriMesh sphere = shapes::icosphere(3, 1.0);
  for (auto& t : sphere.triangles) std::swap(t[1], t[2]);
  const CurvatureField k = computeCurvature(sphere);
  EXPECT_LT(k.mean.maxCoeff(), 0.0);
}

TEST(Curvature, TorusTotalGaussianCurvatureIsZero) {
  const TriMesh torus = shapes::torus(2.0, 0.7, 64, 32);
  const CurvatureField k = computeCurvature(torus);
  EXPECT_NEAR(k.gaussian.dot(vertexAreas(torus)), 0.0, 1e-9);
  // Outer equator convex (K > 0), inner equator saddle (K < 0).
  EXPECT_GT(k.gaussian[0], 0.0);       // u = 0, v = 0: outer
  EXPECT_LT(k.gaussian[16], 0.0);      // u = 0, v = pi: inner
}

TEST(Laplacian, StiffnessAnnihilatesConstantsAndIsSymmetric) {
  const TriMesh sphere = shapes::icosphere(3);
  const SparseMatrix c = cotanStiffness(sphere);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(sphere.numVertices());
  EXPECT_LT((c * ones).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((SparseMatrix(c.transpose()) - c).norm(), 1e-10);
}

TEST(Laplacian, CornerTableSumsToTheAngleDeficitsAndTheStiffness) {
  const TriMesh sphere = shapes::icosphere(3);
  const CornerTable table = cornerTable(sphere);
  ASSERT_EQ(table.angle.size(), sphere.triangles.size());
  Eigen::VectorXd deficit = Eigen::VectorXd::Constant(sphere.numVertices(), 2.0 * M_PI);
  Eigen::MatrixXd offDiagonal = Eigen::MatrixXd::Zero(sphere.numVertices(), sphere.numVertices());
  for (std::size_t f = 0; f < sphere.triangles.size(); ++f) {
    const auto& t = sphere.triangles[f];
    EXPECT_NEAR(table.angle[f][0] + table.angle[f][1] + table.angle[f][2], M_PI, 1e-12);
    for (int k = 0; k < 3; ++k) {
      deficit[t[(k + 2) % 3]] -= table.angle[f][k];
      offDiagonal(t[k], t[(k + 1) % 3]) -= table.halfCotangent[f][k];
      offDiagonal(t[(k + 1) % 3], t[k]) -= table.halfCotangent[f][k];
    }
  }
  EXPECT_LT((deficit - angleDeficits(sphere)).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::MatrixXd stiffness = Eigen::MatrixXd(cotanStiffness(sphere));
  stiffness.diagonal().setZero();
  EXPECT_LT((offDiagonal - stiffness).cwiseAbs().maxCoeff(), 1e-12);
}
