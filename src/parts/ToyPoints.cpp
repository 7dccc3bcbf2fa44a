#include "parts/ToyPoints.h"

#include "learn/MeshPoints.h"
#include "util/SplitMix.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plush {
namespace {

Eigen::Vector3d unitVector(SplitMix& random) {
  for (;;) {
    const Eigen::Vector3d v(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const double n = v.squaredNorm();
    if (n > 1e-6 && n <= 1.0) return v / std::sqrt(n);
  }
}

double partArea(const ToyPart& part) {
  if (part.shape == ToyPart::Shape::Capsule) {
    const double r = part.radii.x();
    return 2.0 * M_PI * r * (part.end - part.center).norm() + 4.0 * M_PI * r * r;
  }
  // Knud Thomsen's approximation (within 1.1 %).
  const double p = 1.6075, a = std::pow(part.radii.x(), p), b = std::pow(part.radii.y(), p), c = std::pow(part.radii.z(), p);
  return 4.0 * M_PI * std::pow((a * b + a * c + b * c) / 3.0, 1.0 / p);
}

struct SurfaceSample {
  Eigen::Vector3d point, normal;
};

// A point spread by area over the part's surface, with its outward normal.
SurfaceSample samplePart(const ToyPart& part, SplitMix& random) {
  if (part.shape == ToyPart::Shape::Capsule) {
    const double r = part.radii.x();
    const Eigen::Vector3d axis = part.end - part.center;
    const double length = axis.norm();
    if (random.uniform(0, 1) < length / (length + 2.0 * r)) {  // the cylinder's share of the area
      const Eigen::Vector3d d = axis / length;
      const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
      const double angle = random.uniform(0, 2 * M_PI);
      const Eigen::Vector3d n = std::cos(angle) * u + std::sin(angle) * v;
      return {part.center + random.uniform(0, 1) * axis + r * n, n};
    }
    const Eigen::Vector3d n = unitVector(random);
    return {(n.dot(axis) < 0 ? part.center : part.end) + r * n, n};
  }
  // An ellipsoid: a direction on the sphere mapped onto it, kept in
  // proportion to the area element there (rejection sampling).
  const Eigen::Vector3d& radii = part.radii;
  const double most = 1.0 / radii.minCoeff();
  for (;;) {
    const Eigen::Vector3d u = unitVector(random);
    const Eigen::Vector3d scaled = u.cwiseQuotient(radii);
    if (random.uniform(0, most) > scaled.norm()) continue;
    const Eigen::Vector3d local = u.cwiseProduct(radii);
    return {part.center + part.frame * local, (part.frame * scaled).normalized()};
  }
}

Eigen::Vector3d blendedGradient(const ToyModel& toy, const Eigen::Vector3d& p, double blend) {
  const double h = 1e-5;
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d a = p, b = p;
    a[k] += h, b[k] -= h;
    g[k] = (blendedDistance(toy, a, blend) - blendedDistance(toy, b, blend)) / (2 * h);
  }
  return g;
}

// Newton steps along the gradient onto the zero set.
Eigen::Vector3d projectOntoBlend(const ToyModel& toy, Eigen::Vector3d p, double blend) {
  for (int step = 0; step < 6; ++step) {
    const double d = blendedDistance(toy, p, blend);
    if (std::abs(d) < 1e-7) break;
    const Eigen::Vector3d g = blendedGradient(toy, p, blend);
    const double g2 = g.squaredNorm();
    if (!(g2 > 1e-12)) break;
    p -= d * g / g2;
  }
  return p;
}

int nearestPart(const ToyModel& toy, const Eigen::Vector3d& p) {
  int best = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < toy.parts.size(); ++k) {
    const double d = partSignedDistance(toy.parts[k], p);
    if (d < nearest) nearest = d, best = static_cast<int>(k);
  }
  return best;
}

}  // namespace

double blendedDistance(const ToyModel& toy, const Eigen::Vector3d& p, double blend) {
  double nearest = std::numeric_limits<double>::infinity();
  std::vector<double> d;
  for (const ToyPart& part : toy.parts) nearest = std::min(nearest, d.emplace_back(partSignedDistance(part, p)));
  if (!(blend > 0)) return nearest;
  double sum = 0.0;
  for (double di : d) sum += std::exp(-(di - nearest) / blend);
  return nearest - blend * std::log(sum);
}

PointCloud toyPoints(const ToyModel& toy, const ToyPointOptions& options) {
  SplitMix random(options.seed);
  std::vector<double> cumulative;
  double total = 0.0;
  for (const ToyPart& part : toy.parts) cumulative.push_back(total += partArea(part));
  PointCloud cloud;
  while (cloud.size() < options.points) {
    const double at = random.uniform(0, total);
    const std::size_t k = std::min(toy.parts.size() - 1, static_cast<std::size_t>(std::upper_bound(
                                                             cumulative.begin(), cumulative.end(), at) - cumulative.begin()));
    SurfaceSample s = samplePart(toy.parts[k], random);
    bool inside = false;
    for (std::size_t j = 0; j < toy.parts.size() && !inside; ++j)
      inside = j != k && partSignedDistance(toy.parts[j], s.point) < 0;
    if (inside) continue;
    int part = static_cast<int>(k);
    if (options.blend > 0) {
      s.point = projectOntoBlend(toy, s.point, options.blend);
      s.normal = blendedGradient(toy, s.point, options.blend).normalized();
      part = nearestPart(toy, s.point);
    }
    for (int c = 0; c < 3; ++c) {
      cloud.xyz.push_back(static_cast<float>(s.point[c]));
      cloud.normals.push_back(static_cast<float>(s.normal[c]));
    }
    cloud.category.push_back(static_cast<int>(toy.parts[part].category));
  }
  if (options.augment) {
    // Up is +y: turned about it, tilted up to 8 degrees, mirrored in x half
    // the time, stretched 0.85 to 1.15 along each axis (normals by the
    // inverse transpose).
    const double kDegree = M_PI / 180.0;
    Eigen::Matrix3d turn = (Eigen::AngleAxisd(random.uniform(-8, 8) * kDegree, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(random.uniform(-8, 8) * kDegree, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(random.uniform(0, 360) * kDegree, Eigen::Vector3d::UnitY()))
                               .toRotationMatrix();
    Eigen::Vector3d stretch(random.uniform(0.85, 1.15), random.uniform(0.85, 1.15), random.uniform(0.85, 1.15));
    if (random.chance(0.5)) stretch.x() = -stretch.x();
    const Eigen::Matrix3d shape = turn * stretch.asDiagonal();
    const Eigen::Matrix3d normalShape = shape.inverse().transpose();
    for (int i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = shape * Eigen::Vector3d(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]);
      const Eigen::Vector3d n =
          (normalShape * Eigen::Vector3d(cloud.normals[3 * i], cloud.normals[3 * i + 1], cloud.normals[3 * i + 2])).normalized();
      for (int c = 0; c < 3; ++c) {
        cloud.xyz[3 * i + c] = static_cast<float>(p[c]);
        cloud.normals[3 * i + c] = static_cast<float>(n[c]);
      }
    }
  }
  if (options.normalize) normalizeCloud(cloud);
  if (options.augment)
    for (float& x : cloud.xyz) x += static_cast<float>(random.uniform(-0.004, 0.004));
  return cloud;
}

TriMesh blendJunctions(const TriMesh& mesh, const ToyModel& toy, double blend) {
  TriMesh out = mesh;
  if (blend > 0)
    for (Eigen::Vector3d& p : out.positions) p = projectOntoBlend(toy, p, blend);
  return out;
}

}  // namespace plush

namespace plush {

PointCloud trainingCloud(const ToyTrainingSet& set, std::uint64_t index) {
  SplitMix random(index ^ 0x5eedf00dull);
  const unsigned seed = set.firstSeed + static_cast<unsigned>(index % static_cast<std::uint64_t>(std::max(1, set.toys)));
  ToyPointOptions options;
  options.points = set.points;
  options.seed = random.next();
  if (random.chance(set.smoothShare)) options.blend = random.uniform(set.minBlend, set.maxBlend);
  return toyPoints(makeToyModel(seed), options);
}

}  // namespace plush
