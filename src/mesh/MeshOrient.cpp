#include "mesh/MeshOrient.h"

#include "mesh/Errors.h"
#include "mesh/MeshTopology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <utility>

namespace plush {
namespace {

// +1 when face f traverses edge (a, b) from a to b, -1 from b to a.
int edgeDirection(const std::array<int, 3>& t, int a, int b) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) return 1;
    if (t[k] == b && t[(k + 1) % 3] == a) return -1;
  }
  return 0;
}

}  // namespace

int orientOutward(TriMesh& mesh, const std::string& sourceName) {
  const MeshTopology topo = buildTopology(mesh);
  const int nf = mesh.numTriangles();
  std::vector<int> component(nf, -1);
  std::vector<char> flip(nf, 0);
  std::vector<int> stack;
  int numComponents = 0;
  for (int seed = 0; seed < nf; ++seed) {
    if (component[seed] >= 0) continue;
    component[seed] = numComponents;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int e = topo.faceEdges[f][k];
        const auto [a, b] = std::pair(topo.edges[e][0], topo.edges[e][1]);
        const int df = edgeDirection(mesh.triangles[f], a, b) * (flip[f] ? -1 : 1);
        for (int g : topo.edgeFaces[e]) {
          if (g == f) continue;
          // Neighbours must traverse the shared edge in opposite directions.
          const int dgRaw = edgeDirection(mesh.triangles[g], a, b);
          if (component[g] < 0) {
            component[g] = numComponents;
            flip[g] = (dgRaw == df) ? 1 : 0;
            stack.push_back(g);
          } else if (dgRaw * (flip[g] ? -1 : 1) == df) {
            throw InvalidInput(sourceName + ": the surface is not orientable (a Moebius band): faces " +
                               std::to_string(f) + " and " + std::to_string(g) +
                               " cannot agree on a side of edge " + std::to_string(a) + "-" +
                               std::to_string(b));
          }
        }
      }
    }
    ++numComponents;
  }
  // Signed volume per component (divergence theorem), after the agreed flips.
  std::vector<double> volume(numComponents, 0.0);
  for (int f = 0; f < nf; ++f) {
    auto t = mesh.triangles[f];
    if (flip[f]) std::swap(t[1], t[2]);
    volume[component[f]] +=
        mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
  }
  int flipped = 0;
  for (int f = 0; f < nf; ++f) {
    const bool doFlip = (flip[f] != 0) != (volume[component[f]] < 0.0);
    if (doFlip) {
      std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
      ++flipped;
    }
  }
  return flipped;
}

void rotateToLeastCorner(TriMesh& mesh) {
  for (auto& t : mesh.triangles) {
    const auto least = std::min_element(t.begin(), t.end());
    std::rotate(t.begin(), least, t.end());
  }
}

}  // namespace plush
