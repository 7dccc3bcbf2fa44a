// Componentization of generated toys by their known parts: every component
// is closed, manifold and free of self-intersections, and keeps the part's
// own faces where they were.
#include "mesh/MeshCheck.h"
#include "mesh/MeshRepair.h"
#include "parts/Componentize.h"
#include "parts/MakeToy.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace plush;

TEST(Componentize, EveryPartOfAToyBecomesAClosedComponent) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Toy toy = makeToy(seed);
    const std::vector<PartComponent> components = componentize(toy.united, toy.facePart);
    ASSERT_GE(components.size(), toy.model.parts.size()) << "seed " << seed;
    int faces = 0, holes = 0, faired = 0;
    for (const PartComponent& c : components) {
      const std::string name = "seed " + std::to_string(seed) + " " + toy.model.parts[c.part].name;
      const MeshCheckReport check = checkMesh(c.mesh, name);
      EXPECT_FALSE(check.hasFatal()) << check.text();
      EXPECT_EQ(check.boundaryEdges, 0) << name;
      EXPECT_EQ(check.components, 1) << name;
      EXPECT_EQ(findSelfIntersections(c.mesh).pairs, 0) << name;
      // The part's own faces come first, on the union's vertices, unchanged.
      for (int f = 0; f < c.partFaces; ++f) {
        const int source = c.mesh.sourceFace[f];
        ASSERT_GE(source, 0);
        EXPECT_EQ(toy.facePart[source], c.part);
        for (int k = 0; k < 3; ++k)
          EXPECT_EQ(c.mesh.positions[c.mesh.triangles[f][k]], toy.united.positions[toy.united.triangles[source][k]]);
      }
      faces += c.partFaces;
      holes += c.holes;
      faired += c.faired;
    }
    EXPECT_EQ(faces, toy.united.numTriangles());  // every face in exactly one component
  }
}
