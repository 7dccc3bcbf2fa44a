#include "parts/LearnedParts.h"

#include "learn/MeshPoints.h"
#include "parts/PartRegions.h"
#include "parts/RefineSegmentation.h"
#include "util/ShippedFiles.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <mutex>

#ifndef PLUSH_SEGMENTER_PATH
#define PLUSH_SEGMENTER_PATH "resources/segmenter/pointnet.pt"
#endif

namespace plush {
namespace {

struct UpCandidate {
  const char* name;
  Eigen::Matrix3d toNetwork;  // turns the model so this axis points along +y
};

std::vector<UpCandidate> upCandidates() {
  const double quarter = M_PI / 2;
  auto about = [](double angle, const Eigen::Vector3d& axis) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); };
  return {{"+y", Eigen::Matrix3d::Identity()},
          {"-y", about(2 * quarter, Eigen::Vector3d::UnitZ())},
          {"+z", about(-quarter, Eigen::Vector3d::UnitX())},
          {"-z", about(quarter, Eigen::Vector3d::UnitX())},
          {"+x", about(quarter, Eigen::Vector3d::UnitZ())},
          {"-x", about(-quarter, Eigen::Vector3d::UnitZ())}};
}

struct Votes {
  std::vector<PointCloud> clouds;
  std::vector<std::vector<int>> faces;  // per cloud, the face of each point
};

Votes drawClouds(const TriMesh& mesh, int count, int points, std::uint64_t firstSeed, const Eigen::Matrix3d& turn) {
  Votes votes;
  for (int c = 0; c < count; ++c) {
    std::vector<int> face;
    PointCloud cloud = surfacePoints(mesh, points, firstSeed + static_cast<std::uint64_t>(c), &face);
    rotateCloud(cloud, turn);
    normalizeCloud(cloud);
    votes.clouds.push_back(std::move(cloud));
    votes.faces.push_back(std::move(face));
  }
  return votes;
}

double meanConfidence(const std::vector<float>& p, int categories) {
  double sum = 0.0;
  const std::size_t n = p.size() / static_cast<std::size_t>(categories);
  for (std::size_t i = 0; i < n; ++i)
    sum += *std::max_element(p.begin() + static_cast<long>(i * categories), p.begin() + static_cast<long>((i + 1) * categories));
  return n ? sum / static_cast<double>(n) : 0.0;
}

// The candidate the network is surest in (ties: the earlier), and how sure.
std::size_t surestFrame(const TriMesh& mesh, const std::vector<UpCandidate>& candidates, const PointNetSegmenter& net,
                        int points, double& confidence) {
  // One draw of points, read in each frame.
  const PointCloud drawn = surfacePoints(mesh, points, 0);
  std::vector<PointCloud> probes;
  for (const UpCandidate& c : candidates) {
    PointCloud probe = drawn;
    rotateCloud(probe, c.toNetwork);
    normalizeCloud(probe);
    probes.push_back(std::move(probe));
  }
  const int categories = net.size().categories;
  const std::size_t perCloud = static_cast<std::size_t>(points) * static_cast<std::size_t>(categories);
  const std::vector<float> probed = net.probabilities(probes);
  std::size_t best = 0;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::vector<float> p(probed.begin() + static_cast<long>(c * perCloud),
                               probed.begin() + static_cast<long>((c + 1) * perCloud));
    const double mean = meanConfidence(p, categories);
    if (c == 0 || mean > confidence + 1e-6) best = c, confidence = mean;
  }
  return best;
}

// Per face, `categories` probabilities: the mean of the points on it, then
// Jacobi rounds that add the neighbours' (carrying votes to faces no point
// fell on).
std::vector<double> faceProbabilities(const TriMesh& mesh, const MeshTopology& topo, const Votes& votes,
                                      const std::vector<float>& p, int categories, int rounds) {
  const int nf = mesh.numTriangles();
  const std::size_t perCloud = votes.clouds.empty() ? 0 : static_cast<std::size_t>(votes.clouds[0].size()) * categories;
  std::vector<double> sum(static_cast<std::size_t>(nf) * categories, 0.0), count(static_cast<std::size_t>(nf), 0.0);
  for (std::size_t c = 0; c < votes.clouds.size(); ++c)
    for (std::size_t i = 0; i < votes.faces[c].size(); ++i) {
      const int f = votes.faces[c][i];
      count[f] += 1.0;
      for (int k = 0; k < categories; ++k) sum[f * categories + k] += p[c * perCloud + i * categories + k];
    }
  std::vector<double> prob(sum.size(), 1.0 / categories), next(sum.size());
  for (int f = 0; f < nf; ++f)
    if (count[f] > 0)
      for (int k = 0; k < categories; ++k) prob[f * categories + k] = sum[f * categories + k] / count[f];
  for (int round = 0; round < rounds; ++round) {
    for (int f = 0; f < nf; ++f) {
      double weight = count[f];
      for (int k = 0; k < categories; ++k) next[f * categories + k] = sum[f * categories + k];
      for (int e : topo.faceEdges[f])
        for (int g : topo.edgeFaces[e]) {
          if (g == f) continue;
          weight += 1.0;
          for (int k = 0; k < categories; ++k) next[f * categories + k] += prob[g * categories + k];
        }
      if (weight > 0)
        for (int k = 0; k < categories; ++k) next[f * categories + k] /= weight;
    }
    prob.swap(next);
  }
  return prob;
}

// Per group of `categories` values, the index of the largest.
std::vector<int> mostLikely(const std::vector<double>& values, int categories) {
  std::vector<int> out(values.size() / static_cast<std::size_t>(categories));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto first = values.begin() + static_cast<long>(i * categories);
    out[i] = static_cast<int>(std::max_element(first, first + categories) - first);
  }
  return out;
}

}  // namespace

LearnedParts segmentLearned(const TriMesh& mesh, const MeshTopology& topo, const PointNetSegmenter& net,
                            const LearnedPartsOptions& options) {
  const int nf = mesh.numTriangles();
  const int categories = net.size().categories;
  LearnedParts out;
  if (nf == 0) return out;
  const std::vector<UpCandidate> candidates = upCandidates();
  const std::size_t frame = surestFrame(mesh, candidates, net, options.points, out.confidence);
  out.up = candidates[frame].name;
  const Votes votes = drawClouds(mesh, std::max(1, options.clouds), options.points, 1, candidates[frame].toNetwork);
  const std::vector<double> prob =
      faceProbabilities(mesh, topo, votes, net.probabilities(votes.clouds), categories, options.smoothingRounds);
  out.faceCategory = mostLikely(prob, categories);

  const int regions = connectedRegions(topo, out.faceCategory, out.roughPart);
  out.parts = mergeSmallRegions(mesh, topo, options.minPartArea, regions, out.roughPart);
  // Each part's category: the one most of its area has.
  std::vector<double> area(static_cast<std::size_t>(out.parts) * categories, 0.0);
  for (int f = 0; f < nf; ++f) area[out.roughPart[f] * categories + out.faceCategory[f]] += triangleArea(mesh, f);
  out.partCategory = mostLikely(area, categories);
  if (!options.refine) {
    out.facePart = out.roughPart;
    return out;
  }
  // The graph cut weighs the network's word against the creases: where
  // parts meet without one, the probabilities hold the boundary.
  RefineOptions refine;
  if (options.probabilityWeight > 0)
    refine.labelCost = [&](int f, int part) {
      const double p = prob[f * categories + out.partCategory[part]];
      return -options.probabilityWeight * std::log(std::max(p, 1e-4));
    };
  out.facePart = refinePartBoundaries(mesh, topo, out.roughPart, refine);
  return out;
}

std::string shippedSegmenterPath() {
  return shippedFile("share/plushlab/segmenter/pointnet.pt", PLUSH_SEGMENTER_PATH);
}

const PointNetSegmenter& shippedSegmenter() {
  static std::once_flag once;
  static std::unique_ptr<PointNetSegmenter> net;
  std::call_once(once, [] { net = std::make_unique<PointNetSegmenter>(PointNetSegmenter::load(shippedSegmenterPath())); });
  return *net;
}

}  // namespace plush
