#include "flatten/Unfolding.h"

#include "mesh/Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace plush {
namespace {
// Lengths may break a triangle's inequality by this much of its perimeter
// (a sliver beside a closing change) before the triangle cannot be made.
constexpr double kMaxInequalityBreak = 1e-3;
}  // namespace

std::vector<Eigen::Vector2d> unfoldFromLengths(const TriMesh& disk, const std::vector<int>& loop,
                                               const Eigen::VectorXd& loopLengths) {
  const int n = disk.numVertices();
  const int nt = disk.numTriangles();
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<int, int>, double> boundaryLength;
  for (std::size_t k = 0; k < loop.size(); ++k)
    boundaryLength[key(loop[k], loop[(k + 1) % loop.size()])] = loopLengths[static_cast<Eigen::Index>(k)];
  auto length = [&](int a, int b) {
    const auto it = boundaryLength.find(key(a, b));
    return it != boundaryLength.end() ? it->second : (disk.positions[a] - disk.positions[b]).norm();
  };
  // Triangles across each inner edge (the dual graph of such a disk is a tree).
  std::map<std::pair<int, int>, std::vector<int>> edgeTriangles;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) edgeTriangles[key(disk.triangles[t][k], disk.triangles[t][(k + 1) % 3])].push_back(t);

  std::vector<Eigen::Vector2d> uv(n, Eigen::Vector2d::Zero());
  std::vector<char> placed(n, 0), done(nt, 0);
  // Third corner c of the counter-clockwise triangle (a, b, c) with a and b placed.
  auto placeThird = [&](int a, int b, int c) {
    const double ab = (uv[b] - uv[a]).norm(), ac = length(a, c), bc = length(b, c);
    const double slack = std::min({ac + bc - ab, ab + ac - bc, ab + bc - ac});
    if (!(ab > 0) || slack < -kMaxInequalityBreak * (ab + ac + bc))
      throw SolverFailure("unfolding: a triangle's lengths break the triangle inequality");
    const double along = (ab * ab + ac * ac - bc * bc) / (2 * ab);
    double up = std::sqrt(std::max(0.0, ac * ac - along * along));
    // A sliver (collinear to 1e-12 in 3D, as some meshes have) that the
    // closing's changes leave flat or just past flat keeps its 3D height.
    if (!(slack > 0) || !(up > 0)) {
      const Eigen::Vector3d u = disk.positions[b] - disk.positions[a], v = disk.positions[c] - disk.positions[a];
      up = u.norm() > 0 ? u.cross(v).norm() / u.norm() : 0.0;
    }
    const Eigen::Vector2d x = (uv[b] - uv[a]) / ab, y(-x.y(), x.x());
    uv[c] = uv[a] + along * x + up * y;
    placed[c] = 1;
  };
  std::vector<int> queue{0};
  done[0] = 1;
  {
    const auto& t = disk.triangles[0];
    uv[t[1]] = Eigen::Vector2d(length(t[0], t[1]), 0.0);
    placed[t[0]] = placed[t[1]] = 1;
    placeThird(t[0], t[1], t[2]);
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto& t = disk.triangles[queue[q]];
    for (int k = 0; k < 3; ++k) {
      for (int next : edgeTriangles[key(t[k], t[(k + 1) % 3])]) {
        if (done[next]) continue;
        done[next] = 1;
        queue.push_back(next);
        // In `next`, the shared edge runs the other way round: (b, a), then c.
        const auto& s = disk.triangles[next];
        for (int j = 0; j < 3; ++j)
          if (placed[s[j]] && placed[s[(j + 1) % 3]] && !placed[s[(j + 2) % 3]])
            placeThird(s[j], s[(j + 1) % 3], s[(j + 2) % 3]);
      }
    }
  }
  return uv;
}

}  // namespace plush
