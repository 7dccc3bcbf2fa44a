#include "templates/MakeTemplates.h"

#include "mesh/Errors.h"
#include "mesh/MeshTopology.h"
#include "parts/Componentize.h"
#include "parts/MeshUnion.h"
#include "parts/ToyModel.h"
#include "templates/SphericalMap.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

namespace plush {
namespace {

constexpr double kDegree = M_PI / 180.0;

ToyPart ellipsoidPart(const Eigen::Vector3d& center, const Eigen::Vector3d& radii,
                      const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity()) {
  return {"", PartCategory::Other, ToyPart::Shape::Ellipsoid, center, Eigen::Vector3d::Zero(), radii, frame};
}

ToyPart capsulePart(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius) {
  return {"", PartCategory::Other, ToyPart::Shape::Capsule, from, to, Eigen::Vector3d::Constant(radius)};
}

SeamPlane plane(const Eigen::Vector3d& normal, double offset, std::vector<std::pair<Eigen::Vector3d, double>> keep = {}) {
  return {normal.normalized(), offset, std::move(keep)};
}

// A meridian plane through the y axis, turned `degrees` from the x axis about y.
SeamPlane meridian(double degrees) {
  return plane(Eigen::Vector3d(std::cos(degrees * kDegree), 0, std::sin(degrees * kDegree)), 0.0);
}

struct TemplateDesign {
  std::string name, category, design;
  ToyPart part;                      // the component's own shape
  std::vector<ToyPart> neighbours;   // where they cut it are its structure lines
  std::vector<SeamPlane> seams;
  double edgeLength = 0.1;
};

// The parts the designs share, in units where the part is about 1 across.
ToyPart roundHead() { return ellipsoidPart(Eigen::Vector3d::Zero(), {1.0, 0.95, 0.97}); }
ToyPart bodyBelowHead() { return ellipsoidPart({0, -1.45, 0}, {1.1, 0.9, 1.0}); }
ToyPart earOnHead(int side) {
  const double at = 35 * kDegree;
  return ellipsoidPart(0.97 * Eigen::Vector3d(side * std::sin(at), std::cos(at), 0), {0.36, 0.36, 0.13},
                       Eigen::AngleAxisd(-side * at, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}
ToyPart snoutOnHead() { return ellipsoidPart({0, -0.2, 0.85}, {0.42, 0.3, 0.38}); }
ToyPart plumpBody() { return ellipsoidPart(Eigen::Vector3d::Zero(), {1.0, 1.3, 0.9}); }
ToyPart headOnBody() { return ellipsoidPart({0, 1.75, 0}, {0.8, 0.75, 0.78}); }
ToyPart armOnBody(int side) { return capsulePart({side * 0.65, 0.55, 0}, {side * 1.5, -0.05, 0.15}, 0.28); }
ToyPart legOnBody(int side) { return capsulePart({side * 0.5, -0.7, 0.1}, {side * 0.6, -1.55, 0.35}, 0.33); }
ToyPart tailOnBody() { return capsulePart({0, -0.6, -0.6}, {0, -0.5, -1.45}, 0.14); }

std::vector<TemplateDesign> designs() {
  std::vector<TemplateDesign> d;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  // Heads: the neck below, ears on top; one with a snout.
  d.push_back({"head_gusset", "head",
               "two side pieces and a centre gusset from the snout over the crown to the nape",
               roundHead(), {bodyBelowHead(), earOnHead(1), earOnHead(-1), snoutOnHead()},
               {plane(x, 0.3), plane(x, -0.3)}});
  d.push_back({"head_centre_seam", "head", "two side pieces joined by one centre seam from the chin over the crown to the nape",
               roundHead(), {bodyBelowHead(), earOnHead(1), earOnHead(-1)}, {plane(x, 0.0)}});
  d.push_back({"head_face_back", "head", "a face piece and a back of the head, joined behind the ears",
               roundHead(), {bodyBelowHead(), earOnHead(1), earOnHead(-1)}, {plane(z, -0.15)}});
  // Bodies: the head on top, arms, legs and (for one) a tail.
  const std::vector<ToyPart> bodyNeighbours = {headOnBody(), armOnBody(1), armOnBody(-1), legOnBody(1), legOnBody(-1)};
  std::vector<ToyPart> withTail = bodyNeighbours;
  withTail.push_back(tailOnBody());
  d.push_back({"body_four_gores", "body", "four gores from the neck to a point between the legs", plumpBody(),
               withTail, {meridian(45), meridian(135)}, 0.11});
  d.push_back({"body_six_gores", "body", "six gores from the neck to a point between the legs", plumpBody(),
               bodyNeighbours, {meridian(0), meridian(60), meridian(120)}, 0.11});
  d.push_back({"body_front_back", "body", "a front and a back joined by side seams through the arms and legs",
               plumpBody(), bodyNeighbours, {plane(z, 0.0)}, 0.11});
  // Limbs: a capsule from the body; the pad's ring just before the tip.
  const ToyPart body = ellipsoidPart({-0.75, 0, 0}, {0.9, 0.9, 0.9});
  const ToyPart arm = capsulePart({0, 0, 0}, {1.2, 0, 0}, 0.3);
  d.push_back({"limb_paw", "limb", "a tube with one seam along its inner side and a round paw pad", arm, {body},
               {plane(z, 0.0, {{-y, 0.0}, {-x, -1.15}}), plane(x, 1.15)}, 0.08});
  const ToyPart hipBody = ellipsoidPart({0, 0.8, 0}, {0.9, 0.9, 0.9});
  const ToyPart leg = capsulePart({0, 0, 0}, {0, -1.0, 0.05}, 0.36);
  d.push_back({"limb_sole", "limb", "a tube with one seam up its back and an oval sole", leg, {hipBody},
               {plane(x, 0.0, {{-z, 0.0}, {y, -0.95}}), plane(y, -0.95)}, 0.08});
  d.push_back({"limb_stub", "limb", "a short tube with one seam along its inner side and a round paw pad",
               capsulePart({0, 0, 0}, {0.55, 0, 0}, 0.3), {body},
               {plane(z, 0.0, {{-y, 0.0}, {-x, -0.5}}), plane(x, 0.5)}, 0.08});
  d.push_back({"limb_nub", "limb", "a stubby arm: a tube with one seam underneath and a round paw pad",
               capsulePart({0, 0, 0}, {0.3, 0, 0}, 0.3), {body},
               {plane(z, 0.0, {{-y, 0.0}, {-x, -0.3}}), plane(x, 0.3)}, 0.08});
  d.push_back({"limb_tube", "limb", "a tube with one seam along its inner side, closed over the tip", arm, {body},
               {plane(z, 0.0, {{-y, 0.0}})}, 0.08});
  d.push_back({"limb_two_piece", "limb", "an upper and an under piece joined all round the limb", arm, {body},
               {plane(y, 0.0)}, 0.08});
  // Ears: flat, half sunk in the head.
  const ToyPart head = ellipsoidPart({0, -0.6, 0}, {0.7, 0.6, 0.7});
  d.push_back({"ear_round", "ear", "a front and a back joined round the rim", ellipsoidPart({0, 0, 0}, {0.5, 0.5, 0.18}),
               {head}, {plane(z, 0.0)}, 0.045});
  d.push_back({"ear_tall", "ear", "a tall front and back joined round the rim",
               ellipsoidPart({0, 0, 0}, {0.38, 0.7, 0.14}), {ellipsoidPart({0, -0.95, 0}, {0.6, 0.55, 0.6})},
               {plane(z, 0.0)}, 0.045});
  // A tail and a snout.
  d.push_back({"tail_one_seam", "tail", "one piece rolled round, with one seam underneath to the tip",
               capsulePart({0, 0, 0}, {1.1, 0, 0}, 0.16), {ellipsoidPart({-0.6, 0, 0}, {0.7, 0.7, 0.7})},
               {plane(z, 0.0, {{-y, 0.0}})}, 0.04});
  d.push_back({"tail_long", "tail", "a long thin tail rolled round, with one seam underneath to the tip",
               capsulePart({0, 0, 0}, {1.4, 0, 0}, 0.12), {ellipsoidPart({-0.6, 0, 0}, {0.7, 0.7, 0.7})},
               {plane(z, 0.0, {{-y, 0.0}})}, 0.035});
  d.push_back({"snout_centre", "snout", "two halves joined by a centre seam over the tip",
               ellipsoidPart({0, 0, 0}, {0.55, 0.4, 0.5}), {ellipsoidPart({0, 0.3, -1.3}, {1.5, 1.5, 1.5})},
               {plane(x, 0.0)}, 0.04});
  return d;
}

SeamTemplate makeTemplate(const TemplateDesign& design) {
  std::vector<TriMesh> surfaces{partSurface(design.part, design.edgeLength)};
  for (const ToyPart& n : design.neighbours) surfaces.push_back(partSurface(n, design.edgeLength));
  const LabelledUnion united = labelledUnion(surfaces, design.edgeLength);
  std::vector<PartComponent> components = componentize(united.mesh, united.faceComponent);
  // The part's own component; several only if a neighbour cut it in two.
  const PartComponent* own = nullptr;
  for (const PartComponent& c : components)
    if (c.part == 0 && (!own || c.partFaces > own->partFaces)) own = &c;
  if (!own) throw SolverFailure("template " + design.name + ": the neighbours swallowed the part");
  SeamTemplate t;
  t.name = design.name;
  t.category = design.category;
  t.design = design.design;
  t.mesh.positions = own->mesh.positions;
  t.mesh.triangles = own->mesh.triangles;
  for (const SeamPlane& p : design.seams)
    for (auto& seam : planeSections(t.mesh, own->partFaces, p)) t.seams.push_back(std::move(seam));
  t.structureLines = ownFacesBorder(t.mesh, own->partFaces);
  const SphericalMap sphere = sphericalMap(t.mesh);
  if (sphere.flippedTriangles || sphere.foldedVertices)
    throw SolverFailure("template " + design.name + ": its sphere map folds (" +
                        std::to_string(sphere.flippedTriangles) + " flipped triangles)");
  t.sphere = sphere.onSphere;
  return t;
}

}  // namespace

std::vector<std::vector<SurfacePoint>> planeSections(const TriMesh& mesh, int ownFaces, const SeamPlane& plane) {
  const MeshTopology topo = buildTopology(mesh);
  std::vector<double> side(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v) {
    side[v] = plane.normal.dot(mesh.positions[v]) - plane.offset;
    if (std::abs(side[v]) < 1e-12) side[v] = 1e-12;  // a vertex on the plane counts as above it
  }
  auto crossing = [&](int e) {
    const auto [a, b] = topo.edges[e];
    const double t = side[a] / (side[a] - side[b]);
    return std::make_pair(t, (1 - t) * mesh.positions[a] + t * mesh.positions[b]);
  };
  auto kept = [&](const Eigen::Vector3d& p) {
    for (const auto& [m, e] : plane.keep)
      if (m.dot(p) < e) return false;
    return true;
  };
  // One segment per own face the plane crosses, between two crossed edges.
  struct Segment { int face, from, to; };
  std::vector<Segment> segments;
  std::map<int, std::vector<int>> atEdge;  // crossed edge -> segments
  for (int f = 0; f < ownFaces; ++f) {
    std::vector<int> crossed;
    for (int e : topo.faceEdges[f])
      if ((side[topo.edges[e][0]] > 0) != (side[topo.edges[e][1]] > 0)) crossed.push_back(e);
    if (crossed.size() != 2) continue;
    if (!kept(0.5 * (crossing(crossed[0]).second + crossing(crossed[1]).second))) continue;
    atEdge[crossed[0]].push_back(static_cast<int>(segments.size()));
    atEdge[crossed[1]].push_back(static_cast<int>(segments.size()));
    segments.push_back({f, crossed[0], crossed[1]});
  }
  auto pointOn = [&](int e, int face) {
    SurfacePoint p;
    p.face = face;
    p.barycentric.setZero();
    const double t = crossing(e).first;
    for (int k = 0; k < 3; ++k) {
      if (mesh.triangles[face][k] == topo.edges[e][0]) p.barycentric[k] = 1 - t;
      if (mesh.triangles[face][k] == topo.edges[e][1]) p.barycentric[k] = t;
    }
    return p;
  };
  // Chains: from each open end first (an edge with one segment), then loops.
  std::vector<char> used(segments.size(), 0);
  std::vector<std::vector<SurfacePoint>> out;
  auto walk = [&](int start, int edge) {
    std::vector<SurfacePoint> chain{pointOn(edge, segments[start].face)};
    for (int s = start; s >= 0 && !used[s];) {
      used[s] = 1;
      edge = segments[s].from == edge ? segments[s].to : segments[s].from;
      chain.push_back(pointOn(edge, segments[s].face));
      int next = -1;
      for (int t : atEdge[edge])
        if (!used[t]) next = t;
      s = next;
    }
    if (chain.size() >= 3) out.push_back(std::move(chain));
  };
  for (const auto& [edge, list] : atEdge)
    if (list.size() == 1 && !used[list[0]]) walk(list[0], edge);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(static_cast<int>(s), segments[s].from);
  return out;
}

std::vector<std::vector<int>> ownFacesBorder(const TriMesh& mesh, int ownFaces) {
  const MeshTopology topo = buildTopology(mesh);
  // Directed border edges as the own faces run them, chained head to tail.
  std::map<int, int> next;
  for (int f = 0; f < ownFaces; ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = topo.faceEdges[f][k];
      const auto& faces = topo.edgeFaces[e];
      const int other = faces[0] == f ? faces[1] : faces[0];
      if (other >= ownFaces) next[mesh.triangles[f][k]] = mesh.triangles[f][(k + 1) % 3];
    }
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    std::vector<int> loop{next.begin()->first};
    for (auto it = next.find(loop.back()); it != next.end(); it = next.find(loop.back())) {
      const int to = it->second;
      next.erase(it);
      if (to == loop.front()) break;
      loop.push_back(to);
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<SeamTemplate> makeTemplateLibrary() {
  std::vector<SeamTemplate> library;
  for (const TemplateDesign& design : designs()) library.push_back(makeTemplate(design));
  return library;
}

}  // namespace plush
