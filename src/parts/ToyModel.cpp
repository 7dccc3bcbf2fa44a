#include "parts/ToyModel.h"

#include "mesh/Primitives.h"
#include "util/SplitMix.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plush {
namespace {

constexpr double kDegree = M_PI / 180.0;

ToyPart ellipsoid(std::string name, PartCategory category, const Eigen::Vector3d& center, const Eigen::Vector3d& radii,
                  const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity()) {
  return {std::move(name), category, ToyPart::Shape::Ellipsoid, center, Eigen::Vector3d::Zero(), radii, frame};
}

ToyPart capsule(std::string name, PartCategory category, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                double radius) {
  return {std::move(name), category, ToyPart::Shape::Capsule, from, to, Eigen::Vector3d::Constant(radius)};
}

}  // namespace

const char* partCategoryName(PartCategory category) {
  switch (category) {
    case PartCategory::Head: return "head";
    case PartCategory::Body: return "body";
    case PartCategory::Arm: return "arm";
    case PartCategory::Leg: return "leg";
    case PartCategory::Ear: return "ear";
    case PartCategory::Tail: return "tail";
    case PartCategory::Nose: return "nose";
    case PartCategory::Other: return "other";
  }
  return "other";
}

ToyModel makeToyModel(unsigned seed) {
  SplitMix random(seed);
  ToyModel toy;
  toy.seed = seed;
  const Eigen::Vector3d body(random.uniform(0.35, 0.5), random.uniform(0.45, 0.65), random.uniform(0.3, 0.45));
  toy.parts.push_back(ellipsoid("body", PartCategory::Body, Eigen::Vector3d::Zero(), body));
  const double rh = random.uniform(0.28, 0.4);
  const Eigen::Vector3d head(0, body.y() + rh * random.uniform(0.45, 0.7), random.uniform(-0.03, 0.08));
  toy.parts.push_back(ellipsoid("head", PartCategory::Head, head,
                                {rh * random.uniform(0.95, 1.12), rh, rh * random.uniform(0.9, 1.05)}));
  for (int side : {1, -1}) {
    const char* name = side > 0 ? "left" : "right";
    // Arms from the shoulder, out and down, a little forward.
    const double down = random.uniform(15, 65) * kDegree, forward = random.uniform(-15, 30) * kDegree;
    const Eigen::Vector3d shoulder(side * body.x() * 0.65, body.y() * 0.45, 0);
    const Eigen::Vector3d arm(side * std::cos(down) * std::cos(forward), -std::sin(down), std::cos(down) * std::sin(forward));
    const double armLength = random.uniform(0.35, 0.6);
    toy.parts.push_back(capsule(std::string("arm_") + name, PartCategory::Arm, shoulder, shoulder + armLength * arm,
                                random.uniform(0.09, 0.14)));
    // Legs from the hip, down, or forward as when sitting.
    const double sit = random.uniform(0, 75) * kDegree, out = random.uniform(0, 15) * kDegree;
    const Eigen::Vector3d hip(side * body.x() * 0.5, -body.y() * 0.55, random.uniform(0.0, 0.1));
    const Eigen::Vector3d leg(side * std::sin(out), -std::cos(sit) * std::cos(out), std::sin(sit) * std::cos(out));
    toy.parts.push_back(capsule(std::string("leg_") + name, PartCategory::Leg, hip,
                                hip + random.uniform(0.3, 0.5) * leg, random.uniform(0.11, 0.17)));
    // Ears on the top of the head, flat front to back, half sunk.
    const double at = random.uniform(25, 50) * kDegree, re = random.uniform(0.09, 0.15);
    const Eigen::Vector3d ear = head + rh * Eigen::Vector3d(side * std::sin(at), std::cos(at), 0);
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(-side * at, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    toy.parts.push_back(ellipsoid(std::string("ear_") + name, PartCategory::Ear, ear, {re, re, re * 0.35}, tilt));
  }
  if (random.chance(0.8)) {
    const double rs = random.uniform(0.1, 0.15);
    toy.parts.push_back(ellipsoid("snout", PartCategory::Nose, head + Eigen::Vector3d(0, -0.2 * rh, 0.85 * rh),
                                  {rs * 1.1, rs * 0.8, rs}));
  }
  if (random.chance(0.6)) {
    const Eigen::Vector3d from(0, -body.y() * 0.5, -body.z() * 0.7);
    const Eigen::Vector3d to = from + Eigen::Vector3d(0, random.uniform(0, 0.15), -random.uniform(0.2, 0.35) - 0.3 * body.z());
    toy.parts.push_back(capsule("tail", PartCategory::Tail, from, to, random.uniform(0.05, 0.08)));
  }
  return toy;
}

double partSignedDistance(const ToyPart& part, const Eigen::Vector3d& p) {
  if (part.shape == ToyPart::Shape::Capsule) return capsuleDistance(p, part.center, part.end, part.radii.x());
  // The usual first-order estimate k0 (k0 - 1) / k1: exact on the surface
  // and close near it, for flat ears as for round heads.
  const Eigen::Vector3d local = part.frame.transpose() * (p - part.center);
  const double k0 = local.cwiseQuotient(part.radii).norm();
  const double k1 = local.cwiseQuotient(part.radii.cwiseProduct(part.radii)).norm();
  return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -part.radii.minCoeff();
}

TriMesh partSurface(const ToyPart& part, double edgeLength) {
  // Meshed about its own centre (star-shaped there), then placed.
  const Eigen::Vector3d middle = part.shape == ToyPart::Shape::Capsule ? 0.5 * (part.center + part.end) : part.center;
  const double reach = part.shape == ToyPart::Shape::Capsule ? 0.5 * (part.end - part.center).norm() + part.radii.x()
                                                              : part.radii.maxCoeff();
  TriMesh mesh = starShapedSurface([&](const Eigen::Vector3d& q) { return partSignedDistance(part, q + middle); },
                                   2.0 * reach, edgeLength, 5);
  for (auto& p : mesh.positions) p += middle;
  return mesh;
}

std::vector<int> labelFacesByPart(const TriMesh& mesh, const ToyModel& toy) {
  std::vector<int> labels(mesh.numTriangles(), 0);
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const Eigen::Vector3d c = triangleCentroid(mesh, f);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < toy.parts.size(); ++k) {
      const double d = std::abs(partSignedDistance(toy.parts[k], c));
      if (d < best) best = d, labels[f] = static_cast<int>(k);
    }
  }
  return labels;
}

}  // namespace plush
