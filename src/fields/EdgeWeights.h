// Edge weights of the seam graph (seed equations 5.1-5.8); lower is a better
// place for a seam.
//   Wg = |e| / l_max                           geodesic length
//   Ws = 1 - alpha(e) |cos theta|              skeleton direction
//   Wc = 1 / (1 + |H_a| + |H_b|)               curvature
//   W  = Wg^alpha * Ws^beta * Wc^gamma
// theta: angle between e and b_avg(e), the structure-tensor average of the
// bone axes of both end vertices with w_ie = (w_ia + w_ib) / 2; alpha(e) =
// sum_i w_ie |cos phi_i| (phi_i between b_i and b_avg).
#pragma once

#include "fields/BoneWeights.h"
#include "mesh/MeshTopology.h"

#include <Eigen/Core>

#include <vector>

namespace plush {

struct EdgeWeightOptions {
  double alpha = 0.3;  // exponent of Wg
  double beta = 0.3;   // exponent of Ws
  double gamma = 0.8;  // exponent of Wc
};

struct EdgeWeightField {
  Eigen::VectorXd wg, ws, wc, w;  // one per topology edge, in [0, 1]
  Eigen::VectorXd vertexSeamCost; // mean W of the edges at each vertex
};

/// Inputs: mesh and its topology (edge order defines the output order), mean
/// curvature per vertex (mesh units), bone axes (unit or zero) and weights.
EdgeWeightField computeEdgeWeights(const TriMesh& mesh, const MeshTopology& topo,
                                   const Eigen::VectorXd& meanCurvature,
                                   const std::vector<Eigen::Vector3d>& boneAxes,
                                   const VertexBoneWeights& weights,
                                   const EdgeWeightOptions& options = {});

}  // namespace plush
