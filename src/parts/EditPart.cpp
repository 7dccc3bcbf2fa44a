#include "parts/EditPart.h"

#include "mesh/Errors.h"
#include "mesh/MeshTopology.h"
#include "parts/Componentize.h"
#include "parts/LearnedParts.h"
#include "parts/ToyModel.h"
#include "parts/MeshUnion.h"
#include "parts/RefineSegmentation.h"
#include "seams/SegmentationParts.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace plush {
namespace {

// Fill faces (sourceFace -1) take the label of a labelled face across an edge, outwards from the hole's rim.
void labelFills(TriMesh& component, const std::vector<int>& inputLabels) {
  const MeshTopology topo = buildTopology(component);
  std::vector<int> label(component.numTriangles(), -1);
  std::vector<int> frontier;
  for (int f = 0; f < component.numTriangles(); ++f)
    if (component.sourceFace[f] >= 0) label[f] = inputLabels[component.sourceFace[f]], frontier.push_back(f);
  while (!frontier.empty()) {
    std::vector<int> next;
    for (int f : frontier)
      for (int e : topo.faceEdges[f])
        for (int g : topo.edgeFaces[e])
          if (label[g] < 0) label[g] = label[f], next.push_back(g);
    frontier = std::move(next);
  }
  for (int& l : label) l = std::max(l, 0);
  component.faceLabel = std::move(label);
}

}  // namespace

ModelParts modelParts(const TriMesh& mesh, Segmenter segmenter) {
  // Labels numbered 0..parts-1 in the order of their values.
  ModelParts out;
  auto number = [&out](const std::vector<int>& labels) {
    std::map<int, int> ids;
    for (int l : labels) ids.emplace(l, 0);
    for (auto& [label, id] : ids) id = out.parts++;
    for (int l : labels) out.facePart.push_back(ids[l]);
  };
  if (std::set<int>(mesh.faceLabel.begin(), mesh.faceLabel.end()).size() >= 2) {
    number(mesh.faceLabel);
    out.source = "face labels";
  } else if (segmenter == Segmenter::Learned) {
    const LearnedParts learned = segmentLearned(mesh, buildTopology(mesh), shippedSegmenter());
    number(learned.facePart);
    out.categories.assign(out.parts, "");
    for (int f = 0; f < mesh.numTriangles(); ++f)
      out.categories[out.facePart[f]] =
          partCategoryName(static_cast<PartCategory>(learned.partCategory[learned.facePart[f]]));
    out.source = "learned segmentation";
  } else {
    number(refineParts(mesh, buildTopology(mesh), segmentParts(mesh).facePart));
    out.source = "segmentation";
  }
  return out;
}

std::vector<PartSummary> summarizeParts(const TriMesh& mesh, const ModelParts& parts) {
  std::vector<PartSummary> out(parts.parts);
  std::vector<double> area(parts.parts, 0.0);
  double total = 0;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double a = triangleArea(mesh, f);
    area[parts.facePart[f]] += a;
    out[parts.facePart[f]].centroid += a * triangleCentroid(mesh, f);
    total += a;
  }
  for (int k = 0; k < parts.parts; ++k) {
    if (area[k] > 0) out[k].centroid /= area[k];
    out[k].areaFraction = total > 0 ? area[k] / total : 0.0;
  }
  return out;
}

TriMesh partSurface(const TriMesh& mesh, const std::vector<int>& facePart, int part) {
  TriMesh out;
  out.positions = mesh.positions;
  for (int f = 0; f < mesh.numTriangles(); ++f)
    if (facePart[f] == part) out.triangles.push_back(mesh.triangles[f]);
  return out;
}

int partNear(const TriMesh& mesh, const std::vector<int>& facePart, const Eigen::Vector3d& point) {
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    const double d = (triangleCentroid(mesh, f) - point).squaredNorm();
    if (d < bestDistance) bestDistance = d, best = f;
  }
  return best < 0 ? -1 : facePart[best];
}

EditedModel editPart(const TriMesh& mesh, const std::vector<int>& facePart, int part, const PartPlacement& placement) {
  const int parts = facePart.empty() ? 0 : *std::max_element(facePart.begin(), facePart.end()) + 1;
  if (part < 0 || part >= parts || std::find(facePart.begin(), facePart.end(), part) == facePart.end())
    throw InvalidInput("part " + std::to_string(part) + " is not a part of this model (it has parts 0 to " +
                       std::to_string(parts - 1) + ")");
  if (!(placement.scale > 0) || !std::isfinite(placement.scale))
    throw InvalidInput("scale " + std::to_string(placement.scale) + " is not a positive number");
  // Unmoved, the part and the rest would meet along their whole rims, which
  // the corefinement cannot take.
  if (placement.isIdentity())
    throw InvalidInput("part " + std::to_string(part) + " is not moved: give a move, a turn or a scale");
  if (static_cast<int>(facePart.size()) != mesh.numTriangles())
    throw InvalidInput("the parts name " + std::to_string(facePart.size()) + " faces, the model has " +
                       std::to_string(mesh.numTriangles()));
  TriMesh input = mesh;
  ensureFaceArrays(input);

  // The part's label: its face label when it is exactly one, else a new one.
  EditedModel out;
  std::vector<int> inPart(input.numTriangles(), 0);
  std::map<int, int> partLabels, labelFaces;
  for (int f = 0; f < input.numTriangles(); ++f) {
    inPart[f] = facePart[f] == part;
    ++labelFaces[input.faceLabel[f]];
    if (inPart[f]) ++partLabels[input.faceLabel[f]];
  }
  const bool ownLabel = partLabels.size() == 1 && partLabels.begin()->second == labelFaces[partLabels.begin()->first];
  out.partLabel = ownLabel ? partLabels.begin()->first : labelFaces.rbegin()->first + 1;

  // Rotation and scale about the part's area centroid.
  ModelParts binary{inPart, 2, "", {}};
  const Eigen::Vector3d centroid = summarizeParts(input, binary)[1].centroid;
  const Eigen::Vector3d r = placement.rotationDegrees * (M_PI / 180.0);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();

  std::vector<TriMesh> components;
  for (PartComponent& c : componentize(input, inPart)) {
    if (c.part == 1) {
      c.mesh.faceLabel.assign(c.mesh.numTriangles(), out.partLabel);
      for (auto& p : c.mesh.positions) p = centroid + placement.translation + placement.scale * (rotation * (p - centroid));
    } else {
      labelFills(c.mesh, input.faceLabel);
      out.restHoles += c.holes;
    }
    components.push_back(std::move(c.mesh));
  }
  LabelledUnion united = labelledUnion(components, meanEdgeLength(input));
  std::vector<int> pieceOfFace;
  const int pieces = faceComponents(buildTopology(united.mesh), united.mesh.numTriangles(), pieceOfFace);
  if (pieces != 1)
    throw InvalidInput("part " + std::to_string(part) + " moved this way does not touch the rest of the model: the "
                       "union has " + std::to_string(pieces) + " separate surfaces (move it less)");
  out.mesh = std::move(united.mesh);
  out.mesh.faceLabel = std::move(united.faceLabel);
  out.mesh.sourceFace.clear();
  ensureFaceArrays(out.mesh);
  return out;
}

}  // namespace plush
