// Seam templates: the shipped library is what the generator makes, byte for
// byte; every template is a closed genus-0 component with seams on its own
// faces and a one-to-one sphere; the descriptor does not see position,
// turn or scale; mapping a template's seams onto itself or a moved copy
// gives the same seams back within 1 % of the diagonal; and retrieval picks
// a template of the right category for at least 90 % of the parts of toys
// the weights were not tuned on (21-40).
#include "mesh/Errors.h"
#include "mesh/MeshTopology.h"
#include "parts/Componentize.h"
#include "parts/MakeToy.h"
#include "templates/MakeTemplates.h"
#include "templates/SeamMapping.h"
#include "templates/SphericalMap.h"
#include "templates/TemplateSeams.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace plush;
namespace fs = std::filesystem;

namespace {

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double diagonal(const TriMesh& mesh) {
  Eigen::Vector3d lo = mesh.positions[0], hi = lo;
  for (const auto& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

// Distance from `p` to the nearest seam polyline of `t`.
double distanceToSeams(const Eigen::Vector3d& p, const SeamTemplate& t) {
  double best = 1e300;
  for (const auto& seam : t.seams)
    for (std::size_t k = 0; k + 1 < seam.size(); ++k) {
      const Eigen::Vector3d a = surfacePosition(t.mesh, seam[k]), ab = surfacePosition(t.mesh, seam[k + 1]) - a;
      const double s = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (a + s * ab - p).norm());
    }
  return best;
}

std::string categoryOf(PartCategory c) {
  switch (c) {
    case PartCategory::Arm:
    case PartCategory::Leg: return "limb";
    case PartCategory::Nose: return "snout";
    default: return partCategoryName(c);
  }
}

}  // namespace

TEST(Templates, ShippedLibraryIsWhatTheGeneratorMakes) {
  const fs::path dir = fs::temp_directory_path() / "plushlab-templates";
  fs::remove_all(dir);
  writeTemplateLibrary(makeTemplateLibrary(), dir.string());
  std::set<std::string> made, shipped;
  for (const auto& e : fs::directory_iterator(dir)) made.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(defaultTemplateDirectory())) shipped.insert(e.path().filename().string());
  EXPECT_EQ(made, shipped);
  for (const std::string& name : made)
    EXPECT_EQ(fileText(dir / name), fileText(fs::path(defaultTemplateDirectory()) / name))
        << name << " differs: run plushlab make-templates -o resources/templates";
}

TEST(Templates, EveryTemplateIsAClosedComponentWithSeamsAndAOneToOneSphere) {
  const auto library = loadTemplateLibrary("");
  ASSERT_GE(library->templates.size(), 12u);
  std::map<std::string, int> perCategory;
  for (std::size_t i = 0; i < library->templates.size(); ++i) {
    const SeamTemplate& t = library->templates[i];
    ++perCategory[t.category];
    const MeshTopology topo = buildTopology(t.mesh);
    EXPECT_EQ(t.mesh.numVertices() - topo.numEdges() + t.mesh.numTriangles(), 2) << t.name;
    for (const auto& faces : topo.edgeFaces) ASSERT_EQ(faces.size(), 2u) << t.name;
    EXPECT_FALSE(t.seams.empty()) << t.name;
    EXPECT_FALSE(t.structureLines.empty()) << t.name;
    for (const auto& seam : t.seams) EXPECT_GE(seam.size(), 3u) << t.name;
    // The stored sphere tiles the sphere once: its triangles' areas sum to 4 pi, none negative.
    double area = 0.0;
    int negative = 0;
    for (const auto& tri : t.mesh.triangles) {
      const double a = sphericalTriangleArea(library->spheres[i][tri[0]], library->spheres[i][tri[1]],
                                             library->spheres[i][tri[2]]);
      area += a;
      negative += a <= 0;
    }
    EXPECT_EQ(negative, 0) << t.name;
    EXPECT_NEAR(area, 4 * M_PI, 1e-2) << t.name;
  }
  for (const std::string& c : templateCategories()) EXPECT_GE(perCategory[c], 1) << c;
}

TEST(Templates, DescriptorDoesNotSeePositionTurnOrScale) {
  const auto library = loadTemplateLibrary("");
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  for (std::size_t i = 0; i < library->templates.size(); ++i) {
    const SeamTemplate& t = library->templates[i];
    TriMesh moved = t.mesh;
    for (auto& p : moved.positions) p = 2.5 * (turn * p) + Eigen::Vector3d(1, 2, -3);
    const ComponentDescriptor d = describeComponent(moved, linePoints(moved, t.structureLines));
    const TemplateMatch m = bestMatch(d, library->descriptors[i]);
    EXPECT_GT(m.shape, 99.5) << t.name;
    EXPECT_GT(m.structure, 99.5) << t.name;
    // and the best of the library is itself or an equally good design on the same component
    const TemplateMatch best = retrieveTemplates(d, library->descriptors, 1).front();
    EXPECT_NEAR(best.score, m.score, 1e-6) << t.name;
  }
}

TEST(Templates, SeamsMappedOntoTheTemplateOrAMovedCopyComeBackWithinOnePercent) {
  const auto library = loadTemplateLibrary("");
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(3, -1, 2);
  const double scale = 1.7;
  for (std::size_t i = 0; i < library->templates.size(); ++i) {
    const SeamTemplate& t = library->templates[i];
    TriMesh copy = t.mesh;
    for (auto& p : copy.positions) p = scale * (turn * p) + shift;
    const double tolerance = 0.01 * diagonal(t.mesh);
    for (bool moved : {false, true}) {
      const TriMesh& target = moved ? copy : t.mesh;
      const ComponentDescriptor d = describeComponent(target, linePoints(target, t.structureLines));
      const std::vector<Eigen::Vector3d> sphere = moved ? sphericalMap(target).onSphere : library->spheres[i];
      const MappableComponent from{&t.mesh, &library->spheres[i], &library->descriptors[i], &t.structureLines};
      const MappableComponent to{&target, &sphere, &d, &t.structureLines};
      const TemplateMatch match = bestMatch(d, library->descriptors[i]);
      const auto mapped = mapSeams(t.seams, from, to, alignSpheres(from, to, match));
      ASSERT_EQ(mapped.size(), t.seams.size());
      double worst = 0.0;
      for (const auto& seam : mapped)
        for (const SurfacePoint& p : seam) {
          Eigen::Vector3d q = surfacePosition(target, p);
          if (moved) q = turn.transpose() * ((q - shift) / scale);
          worst = std::max(worst, distanceToSeams(q, t));
        }
      EXPECT_LT(worst, tolerance) << t.name << (moved ? " on a moved copy" : " on itself");
    }
  }
}

TEST(Templates, RetrievalPicksTheRightCategoryForNineInTenPartsOfToys) {
  // Parts under 0.3 % of the surface are left out, as the template method
  // leaves them (too small for a template); arms and legs are limbs.
  const auto library = loadTemplateLibrary("");
  int right = 0, parts = 0;
  for (unsigned seed = 21; seed <= 30; ++seed) {
    const Toy toy = makeToy(seed);
    double total = 0.0;
    for (int f = 0; f < toy.united.numTriangles(); ++f) total += triangleArea(toy.united, f);
    for (const PartComponent& c : componentize(toy.united, toy.facePart)) {
      double area = 0.0;
      for (int f = 0; f < c.partFaces; ++f) area += triangleArea(c.mesh, f);
      if (area < 0.003 * total) continue;
      const ComponentDescriptor d = describeComponent(c.mesh, linePoints(c.mesh, ownFacesBorder(c.mesh, c.partFaces)));
      const std::string truth = categoryOf(toy.model.parts[c.part].category);
      const std::string got = library->templates[retrieveTemplates(d, library->descriptors, 1).front().index].category;
      ++parts;
      right += truth == got;
    }
  }
  EXPECT_GE(right, 0.9 * parts);
}

TEST(Templates, AChoiceNamingNoTemplateIsRefused) {
  const auto library = loadTemplateLibrary("");
  const Toy toy = makeToy(3);
  const MeshTopology topo = buildTopology(toy.united);
  TemplateSeamOptions options;
  options.choices[0] = "no_such_template";
  try {
    templateSeams(toy.united, topo, toy.facePart, *library, options);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_template"), std::string::npos) << e.what();
  }
}

TEST(Templates, EveryPartOfAToyGetsItsTemplatesSeamsOnTheModel) {
  const auto library = loadTemplateLibrary("");
  const Toy toy = makeToy(3);
  const MeshTopology topo = buildTopology(toy.united);
  const TemplateSeamResult result = templateSeams(toy.united, topo, toy.facePart, *library);
  int mapped = 0;
  for (const PartTemplate& part : result.parts) {
    if (part.areaFraction < 0.003) continue;
    ASSERT_GE(part.chosen, 0) << "part " << part.part << ": " << part.note;
    EXPECT_EQ(part.best.size(), 4u);
    EXPECT_GT(part.seamEdges, 0) << "part " << part.part << " (" << library->templates[part.chosen].name << ")";
    ++mapped;
  }
  EXPECT_GE(mapped, 8);
  // Template seams stay inside their parts: none runs along a part boundary.
  for (int e = 0; e < topo.numEdges(); ++e) {
    if (result.edgeKinds[e]) {
      EXPECT_EQ(toy.facePart[topo.edgeFaces[e][0]], toy.facePart[topo.edgeFaces[e][1]]);
    }
  }
}
