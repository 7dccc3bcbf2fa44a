// The part segmenters measured on held-out generated toys (seeds below the
// training set's 10000), with creases where parts meet or with smooth
// junctions (--blend), then on the hand-labelled samples (tests/data/labels,
// --samples DIR). Prints per model the part agreement (share of the area
// whose part matches, parts/RefineSegmentation) of the shape-diameter
// segmentation and of the point network, each before and after the graph
// cut, and the network's category accuracy (area-weighted). An experiment,
// not a test: docs/segmenter.md holds its figures.
//   segmenter_agreement [WEIGHTS] [--toys N] [--blend B] [--samples DIR] [--weight W]
#include "PartLabels.h"
#include "learn/PointNetSegmenter.h"
#include "mesh/MeshReader.h"
#include "parts/LearnedParts.h"
#include "parts/MakeToy.h"
#include "parts/RefineSegmentation.h"
#include "parts/ToyPoints.h"
#include "seams/SegmentationParts.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace plush;

namespace {

double categoryAccuracy(const TriMesh& mesh, const std::vector<int>& predicted, const std::vector<int>& truth) {
  double right = 0.0, total = 0.0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double a = triangleArea(mesh, f);
    total += a;
    if (predicted[f] == truth[f]) right += a;
  }
  return total > 0 ? right / total : 0.0;
}

struct Figures {
  double value[6];  // sdf rough, sdf refined, net rough, net refined, category rough, category refined
  std::string up;
  double seconds;
};

Figures measure(const TriMesh& mesh, const std::vector<int>& truthPart, const std::vector<int>& truthCategory,
                const PointNetSegmenter& net, const LearnedPartsOptions& options) {
  const MeshTopology topo = buildTopology(mesh);
  const std::vector<int> sdfRough = segmentParts(mesh).facePart;
  const std::vector<int> sdfRefined = refineParts(mesh, topo, sdfRough);
  const auto start = std::chrono::steady_clock::now();
  const LearnedParts learned = segmentLearned(mesh, topo, net, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<int> refinedCategory(learned.facePart.size());
  for (std::size_t f = 0; f < refinedCategory.size(); ++f) refinedCategory[f] = learned.partCategory[learned.facePart[f]];
  return {{labelAgreement(mesh, sdfRough, truthPart), labelAgreement(mesh, sdfRefined, truthPart),
           labelAgreement(mesh, learned.roughPart, truthPart), labelAgreement(mesh, learned.facePart, truthPart),
           categoryAccuracy(mesh, learned.faceCategory, truthCategory),
           categoryAccuracy(mesh, refinedCategory, truthCategory)},
          learned.up,
          seconds};
}

void print(const std::string& model, double blend, const Figures& f) {
  std::printf("%-11s  %.3f  %9.3f %11.3f  %9.3f %11.3f  %9.3f %11.3f  %s  %.2f\n", model.c_str(), blend, f.value[0],
              f.value[1], f.value[2], f.value[3], f.value[4], f.value[5], f.up.c_str(), f.seconds);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string weights = shippedSegmenterPath(), samples;
  int toys = 10;
  double blend = 0.0;
  LearnedPartsOptions options;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--toys") && i + 1 < argc) toys = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--blend") && i + 1 < argc) blend = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = argv[++i];
    else if (!std::strcmp(argv[i], "--weight") && i + 1 < argc) options.probabilityWeight = std::atof(argv[++i]);
    else weights = argv[i];
  }
  const PointNetSegmenter net = PointNetSegmenter::load(weights);
  std::printf("model        blend  sdf_rough sdf_refined  net_rough net_refined  cat_rough cat_refined  up  net_s\n");
  double sums[6] = {0, 0, 0, 0, 0, 0};
  for (int seed = 1; seed <= toys; ++seed) {
    const Toy toy = makeToy(static_cast<unsigned>(seed));
    const TriMesh mesh = blendJunctions(toy.united, toy.model, blend);
    const std::vector<int> truthPart = blend > 0 ? labelFacesByPart(mesh, toy.model) : toy.facePart;
    std::vector<int> truthCategory;
    for (int part : truthPart) truthCategory.push_back(static_cast<int>(toy.model.parts[part].category));
    const Figures figures = measure(mesh, truthPart, truthCategory, net, options);
    for (int k = 0; k < 6; ++k) sums[k] += figures.value[k];
    print("toy " + std::to_string(seed), blend, figures);
  }
  if (toys > 0)
    std::printf("mean         %.3f  %9.3f %11.3f  %9.3f %11.3f  %9.3f %11.3f\n", blend, sums[0] / toys, sums[1] / toys,
                sums[2] / toys, sums[3] / toys, sums[4] / toys, sums[5] / toys);
  if (!samples.empty())
    for (const char* name : {"bear", "cow", "triceratops"}) {
      const shapes::PartLabels labels = shapes::readPartLabels(std::string(PLUSH_LABELS_DIR) + "/" + name + ".parts");
      const TriMesh mesh = readMesh(samples + "/" + labels.mesh);
      std::vector<int> truthCategory;
      for (int part : labels.facePart) truthCategory.push_back(static_cast<int>(labels.categories[part]));
      print(name, 0.0, measure(mesh, labels.facePart, truthCategory, net, options));
    }
  return 0;
}
