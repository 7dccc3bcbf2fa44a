#include "pattern/MakePattern.h"

#include "seams/SeamCandidates.h"
#include "seams/SegmentationParts.h"

#include <chrono>

namespace plush {

PatternResult makePattern(const PatternRequest& r) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  };
  const TriMesh& mesh = *r.mesh;
  const MeshTopology topo = buildTopology(mesh);
  PatternResult result;
  std::map<std::string, double> timing;

  auto t = Clock::now();
  std::vector<int> facePart;
  if (r.segmentation) {
    SegmentationOptions options;
    options.clusters = r.segmentationClusters;
    options.smoothing = r.segmentationSmoothing;
    facePart = segmentParts(mesh, options).facePart;
  }
  timing["segmentation"] = seconds(t);

  t = Clock::now();
  SeamCandidateInput candidates;
  candidates.mesh = &mesh;
  candidates.topo = &topo;
  candidates.w = r.w;
  candidates.extremePoints = r.extremePoints;
  candidates.facePart = facePart;
  candidates.threads = r.threads;
  result.candidateKinds = buildSeamCandidates(candidates).edgeKinds;
  timing["seam_candidates"] = seconds(t);

  t = Clock::now();
  result.finalKinds = result.candidateKinds;
  result.removal = removeSeamsGreedily(mesh, topo, r.w, r.extremePoints, result.finalKinds, r.removal);
  timing["seam_removal"] = seconds(t);

  t = Clock::now();
  PatternInput assembly;
  assembly.mesh = &mesh;
  assembly.topo = &topo;
  assembly.transform = r.transform;
  assembly.edgeKinds = result.finalKinds;
  assembly.w = r.w;
  assembly.nodes = r.extremePoints;
  assembly.meshName = r.meshName;
  assembly.inputVertices = r.inputVertices;
  assembly.inputFaces = r.inputFaces;
  result.pattern = assemblePattern(assembly, r.layout);
  timing["flatten_and_layout"] = seconds(t);
  result.pattern.seconds = timing;
  return result;
}

}  // namespace plush
