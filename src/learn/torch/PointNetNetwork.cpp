#include "learn/torch/PointNetModule.h"

#include "learn/PointNetBackend.h"
#include "mesh/Errors.h"

#include <algorithm>
#include <limits>

namespace plush {
namespace {

// Indices [B, S] of S points of each cloud spread by farthest-point
// sampling, from its first point (deterministic). Not differentiated.
torch::Tensor farthestPoints(const torch::Tensor& xyz, int count) {
  const auto b = xyz.size(0), n = xyz.size(1);
  torch::Tensor out = torch::empty({b, count}, torch::kLong);
  const torch::Tensor points = xyz.contiguous();
  const float* p = points.data_ptr<float>();
  int64_t* o = out.data_ptr<int64_t>();
  std::vector<float> nearest(static_cast<std::size_t>(n));
  for (long c = 0; c < b; ++c) {
    const float* q = p + c * n * 3;
    std::fill(nearest.begin(), nearest.end(), std::numeric_limits<float>::infinity());
    long last = 0;
    for (int s = 0; s < count; ++s) {
      o[c * count + s] = last;
      long next = 0;
      float far = -1.0f;
      for (long i = 0; i < n; ++i) {
        const float dx = q[3 * i] - q[3 * last], dy = q[3 * i + 1] - q[3 * last + 1], dz = q[3 * i + 2] - q[3 * last + 2];
        nearest[i] = std::min(nearest[i], dx * dx + dy * dy + dz * dz);
        if (nearest[i] > far) far = nearest[i], next = i;
      }
      last = next;
    }
  }
  return out;
}

// Indices [B, S, K]: for each centre, the first K points of its cloud
// within `radius` (in index order), the list padded with the first one.
torch::Tensor ballNeighbours(const torch::Tensor& xyz, const torch::Tensor& centres, double radius, int k) {
  const auto b = xyz.size(0), n = xyz.size(1), s = centres.size(1);
  torch::Tensor out = torch::empty({b, s, k}, torch::kLong);
  const torch::Tensor points = xyz.contiguous(), middles = centres.contiguous();
  const float* p = points.data_ptr<float>();
  const float* m = middles.data_ptr<float>();
  int64_t* o = out.data_ptr<int64_t>();
  const float r2 = static_cast<float>(radius * radius);
  for (long c = 0; c < b; ++c)
    for (long j = 0; j < s; ++j) {
      const float* centre = m + (c * s + j) * 3;
      int64_t* row = o + (c * s + j) * k;
      int found = 0;
      for (long i = 0; i < n && found < k; ++i) {
        const float* q = p + (c * n + i) * 3;
        const float dx = q[0] - centre[0], dy = q[1] - centre[1], dz = q[2] - centre[2];
        if (dx * dx + dy * dy + dz * dz <= r2) row[found++] = i;
      }
      // The centre is a point of the cloud, so one is always found.
      for (int f = std::max(found, 1); f < k; ++f) row[f] = row[0];
      if (found == 0) std::fill(row, row + k, 0);
    }
  return out;
}

// x [B, N, C] gathered at idx [B, ...] (indices into N): [B, ..., C].
torch::Tensor gather(const torch::Tensor& x, const torch::Tensor& idx) {
  const auto b = x.size(0), n = x.size(1), c = x.size(2);
  std::vector<int64_t> shape(idx.sizes().begin(), idx.sizes().end());
  shape.push_back(c);
  std::vector<int64_t> offsetShape(idx.dim(), 1);
  offsetShape[0] = b;
  const torch::Tensor flat = (idx + torch::arange(b, torch::kLong).view(offsetShape) * n).reshape({-1});
  return x.reshape({b * n, c}).index_select(0, flat).view(shape);
}

struct Abstraction {
  torch::Tensor xyz, features;
};

Abstraction abstractSet(torch::nn::Sequential& mlp, const torch::Tensor& xyz, const torch::Tensor& features,
                        int centroids, double radius, int neighbours) {
  torch::Tensor centreIdx, groupIdx;
  {
    torch::NoGradGuard noGrad;
    centreIdx = farthestPoints(xyz, centroids);
  }
  const torch::Tensor centres = gather(xyz, centreIdx);
  {
    torch::NoGradGuard noGrad;
    groupIdx = ballNeighbours(xyz, centres, radius, neighbours);
  }
  const torch::Tensor local = (gather(xyz, groupIdx) - centres.unsqueeze(2)) / radius;
  const torch::Tensor grouped = torch::cat({local, gather(features, groupIdx)}, -1);
  return {centres, std::get<0>(mlp->forward(grouped).max(2))};
}

// Features of the coarse points (xyz2) carried to the fine ones (xyz1) by
// inverse-distance weights of the three nearest, beside the fine level's own.
torch::Tensor propagate(torch::nn::Sequential& mlp, const torch::Tensor& xyz1, const torch::Tensor& xyz2,
                        const torch::Tensor& features1, const torch::Tensor& features2) {
  torch::Tensor carried;
  if (xyz2.size(1) == 1) {
    carried = features2.expand({features2.size(0), xyz1.size(1), features2.size(2)});
  } else {
    torch::Tensor weights, idx;
    {
      torch::NoGradGuard noGrad;
      const auto nearest = torch::cdist(xyz1, xyz2).topk(3, -1, /*largest=*/false);
      weights = 1.0 / (std::get<0>(nearest) + 1e-8);
      weights = weights / weights.sum(-1, true);
      idx = std::get<1>(nearest);
    }
    carried = (gather(features2, idx) * weights.unsqueeze(-1)).sum(2);
  }
  return mlp->forward(features1.defined() ? torch::cat({features1, carried}, -1) : carried);
}

}  // namespace

torch::nn::Sequential sharedMlp(int in, const std::vector<int>& widths) {
  torch::nn::Sequential mlp;
  for (int w : widths) {
    mlp->push_back(torch::nn::Linear(in, w));
    mlp->push_back(torch::nn::ReLU());
    in = w;
  }
  return mlp;
}

CloudBatch toBatch(const std::vector<PointCloud>& clouds) {
  if (clouds.empty()) throw InvalidInput("no point clouds to segment");
  const int n = clouds.front().size();
  const auto b = static_cast<int64_t>(clouds.size());
  CloudBatch out;
  out.xyz = torch::empty({b, n, 3});
  out.normals = torch::empty({b, n, 3});
  const bool labelled = std::all_of(clouds.begin(), clouds.end(), [n](const PointCloud& c) {
    return static_cast<int>(c.category.size()) == n;
  });
  if (labelled) out.category = torch::empty({b, n}, torch::kLong);
  for (int64_t c = 0; c < b; ++c) {
    const PointCloud& cloud = clouds[static_cast<std::size_t>(c)];
    if (cloud.size() != n || cloud.normals.size() != cloud.xyz.size())
      throw InvalidInput("point clouds of one batch must have the same number of points and a normal per point");
    std::copy(cloud.xyz.begin(), cloud.xyz.end(), out.xyz[c].data_ptr<float>());
    std::copy(cloud.normals.begin(), cloud.normals.end(), out.normals[c].data_ptr<float>());
    if (labelled) std::copy(cloud.category.begin(), cloud.category.end(), out.category[c].data_ptr<int64_t>());
  }
  return out;
}

PointNetSegmenter::Module::Module(const PointNetSize& s) : size(s) {
  sa1 = register_module("sa1", sharedMlp(3 + 3, s.mlp1));
  sa2 = register_module("sa2", sharedMlp(3 + s.mlp1.back(), s.mlp2));
  sa3 = register_module("sa3", sharedMlp(3 + s.mlp2.back(), s.mlp3));
  fp3 = register_module("fp3", sharedMlp(s.mlp3.back() + s.mlp2.back(), s.fp3));
  fp2 = register_module("fp2", sharedMlp(s.fp3.back() + s.mlp1.back(), s.fp2));
  fp1 = register_module("fp1", sharedMlp(s.fp2.back() + 6, s.fp1));
  head = register_module("head", torch::nn::Sequential(torch::nn::Linear(s.fp1.back(), s.head), torch::nn::ReLU(),
                                                       torch::nn::Linear(s.head, s.categories)));
}

torch::Tensor PointNetSegmenter::Module::forward(const torch::Tensor& xyz, const torch::Tensor& normals) {
  const Abstraction l1 = abstractSet(sa1, xyz, normals, size.centroids1, size.radius1, size.neighbours1);
  const Abstraction l2 = abstractSet(sa2, l1.xyz, l1.features, size.centroids2, size.radius2, size.neighbours2);
  // The global level: every point of level 2 in one group about the origin.
  const torch::Tensor global = std::get<0>(sa3->forward(torch::cat({l2.xyz, l2.features}, -1)).max(1, true));
  const torch::Tensor origin = torch::zeros({xyz.size(0), 1, 3});
  torch::Tensor f2 = propagate(fp3, l2.xyz, origin, l2.features, global);
  torch::Tensor f1 = propagate(fp2, l1.xyz, l2.xyz, l1.features, f2);
  torch::Tensor f0 = propagate(fp1, xyz, l1.xyz, torch::cat({xyz, normals}, -1), f1);
  return head->forward(f0);
}

namespace {

PointNetSegmenter::Module* create(const PointNetSize& size, unsigned seed) {
  torch::manual_seed(seed);
  return new PointNetSegmenter::Module(size);
}

void destroy(PointNetSegmenter::Module* module) { delete module; }

const PointNetSize& size(const PointNetSegmenter::Module& module) { return module.size; }

std::size_t parameterCount(const PointNetSegmenter::Module& module) {
  std::size_t count = 0;
  for (const auto& p : module.parameters()) count += static_cast<std::size_t>(p.numel());
  return count;
}

// The shape travels with the weights: integers and radii as two tensors.
torch::Tensor shapeIntegers(const PointNetSize& s) {
  std::vector<int64_t> v = {s.categories, s.centroids1, s.neighbours1, s.centroids2, s.neighbours2, s.head};
  for (const std::vector<int>* widths : {&s.mlp1, &s.mlp2, &s.mlp3, &s.fp3, &s.fp2, &s.fp1}) {
    v.push_back(static_cast<int64_t>(widths->size()));
    v.insert(v.end(), widths->begin(), widths->end());
  }
  return torch::tensor(v, torch::kLong);
}

PointNetSize shapeFrom(const torch::Tensor& integers, const torch::Tensor& radii) {
  const std::vector<int64_t> v(integers.data_ptr<int64_t>(), integers.data_ptr<int64_t>() + integers.numel());
  if (v.size() < 6 || radii.numel() != 2) throw std::runtime_error("the shape tensors are malformed");
  PointNetSize s;
  s.categories = static_cast<int>(v[0]), s.centroids1 = static_cast<int>(v[1]), s.neighbours1 = static_cast<int>(v[2]);
  s.centroids2 = static_cast<int>(v[3]), s.neighbours2 = static_cast<int>(v[4]), s.head = static_cast<int>(v[5]);
  std::size_t at = 6;
  for (std::vector<int>* widths : {&s.mlp1, &s.mlp2, &s.mlp3, &s.fp3, &s.fp2, &s.fp1}) {
    if (at >= v.size()) throw std::runtime_error("the shape tensors are malformed");
    const auto count = static_cast<std::size_t>(v[at++]);
    if (count == 0 || at + count > v.size()) throw std::runtime_error("the shape tensors are malformed");
    widths->assign(v.begin() + static_cast<long>(at), v.begin() + static_cast<long>(at + count));
    at += count;
  }
  s.radius1 = radii[0].item<double>(), s.radius2 = radii[1].item<double>();
  return s;
}

void save(const PointNetSegmenter::Module& module, const std::string& path) {
  torch::serialize::OutputArchive archive;
  module.save(archive);
  archive.write("shape_integers", shapeIntegers(module.size));
  archive.write("shape_radii", torch::tensor({module.size.radius1, module.size.radius2}, torch::kDouble));
  try {
    archive.save_to(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("could not write the segmenter to " + path);
  }
}

PointNetSegmenter::Module* load(const std::string& path) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor integers, radii;
    archive.read("shape_integers", integers);
    archive.read("shape_radii", radii);
    auto out = std::make_unique<PointNetSegmenter::Module>(shapeFrom(integers, radii));
    out->load(archive);
    out->eval();
    return out.release();
  } catch (const c10::Error& e) {
    throw InvalidInput(path + ": not a segmenter's weights (" + std::string(e.what_without_backtrace()) + ")");
  } catch (const std::runtime_error& e) {
    throw InvalidInput(path + ": not a segmenter's weights (" + e.what() + ")");
  }
}

std::vector<float> probabilities(PointNetSegmenter::Module& module, const std::vector<PointCloud>& clouds) {
  const CloudBatch batch = toBatch(clouds);
  const TorchThreads one(1);
  const ModuleMode evaluating(module, false);
  torch::NoGradGuard noGrad;
  const torch::Tensor p = torch::softmax(module.forward(batch.xyz, batch.normals), -1).contiguous();
  return std::vector<float>(p.data_ptr<float>(), p.data_ptr<float>() + p.numel());
}

const PointNetBackend kBackend = {kPointNetBackendVersion, create, destroy, load, size, save,
                                  parameterCount, probabilities, trainNetwork, networkLoss};

}  // namespace
}  // namespace plush

extern "C" __attribute__((visibility("default"))) const plush::PointNetBackend* plushPointNetBackend() {
  return &plush::kBackend;
}
