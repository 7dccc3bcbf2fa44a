#include "pattern/PatternJson.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace plush {
namespace {

using nlohmann::json;

// Rounded to 1 / `steps` mm; no "-0.0".
double rounded(double v, double steps) {
  const double r = std::round(v * steps) / steps;
  return r == 0.0 ? 0.0 : r;
}

// Millimetres to a micrometre: enough for cutting, stable across runs.
double round6(double v) { return rounded(v, 1e6); }

json point(const Eigen::Vector2d& p) { return json::array({round6(p.x()), round6(p.y())}); }
json point(const Eigen::Vector3d& p) { return json::array({round6(p.x()), round6(p.y()), round6(p.z())}); }

// A piece's vertex to a picometre, flat and in 3D: a sliver of the input (a
// corner near 180 degrees) flattens to a triangle so thin that rounding its
// corners to a micrometre could turn it over, and a sliver piece whose 3D
// corners lie closer together than a micrometre would read its area wrong.
double round9(double v) { return rounded(v, 1e9); }
json pieceVertex(const Eigen::Vector2d& p) { return json::array({round9(p.x()), round9(p.y())}); }
json pieceVertex(const Eigen::Vector3d& p) { return json::array({round9(p.x()), round9(p.y()), round9(p.z())}); }

json placement(const PatternPlacement& p) {
  return {{"sheet", p.sheet}, {"x", round6(p.x)}, {"y", round6(p.y)}, {"rotation_deg", round6(p.rotationDeg)}};
}

}  // namespace

std::string patternToJson(const Pattern& pattern) {
  json j;
  j["format"] = "plushlab-pattern";
  j["version"] = 1;
  j["units"] = "mm";
  j["source"] = {{"mesh", pattern.meshName},
                 {"vertices", pattern.inputVertices},
                 {"faces", pattern.inputFaces},
                 {"mm_per_unit", pattern.mmPerUnit}};
  if (!pattern.wrap.empty()) {
    json wrap = json::object();
    for (const auto& [key, value] : pattern.wrap) wrap[key] = round6(value);
    j["source"]["wrap"] = wrap;
  }
  json parameters = json::object();
  for (const auto& [key, value] : pattern.parameters) parameters[key] = value;
  j["parameters"] = parameters;
  if (!pattern.seamEdits.empty()) {
    json edits = json::array();
    for (const SeamEditOutcome& e : pattern.seamEdits)
      edits.push_back({{"action", seamEditActionName(e.edit.action)},
                       {"point", {round6(e.edit.point[0]), round6(e.edit.point[1]), round6(e.edit.point[2])}},
                       {"applied", e.applied},
                       {"message", e.message}});
    j["seam_edits"] = edits;
  }
  json pieces = json::array();
  for (const auto& p : pattern.pieces) {
    json piece;
    piece["id"] = p.id;
    piece["name"] = p.name;
    piece["mirror_of"] = p.mirrorOf.empty() ? json(nullptr) : json(p.mirrorOf);
    piece["faces"] = p.faces;
    json v2 = json::array(), v3 = json::array(), tris = json::array(), cut = json::array();
    for (const auto& x : p.vertices2d) v2.push_back(pieceVertex(x));
    for (const auto& x : p.vertices3d) v3.push_back(pieceVertex(x));
    for (const auto& t : p.triangles) tris.push_back(json::array({t[0], t[1], t[2]}));
    for (const auto& x : p.cutOutline) cut.push_back(point(x));
    piece["vertices_2d"] = v2;
    piece["vertex_source"] = p.vertexSource;
    piece["vertices_3d"] = v3;
    piece["triangles"] = tris;
    piece["triangle_faces"] = p.triangleFaces;
    piece["outline"] = p.outline;
    piece["cut_outline"] = cut;
    piece["placement"] = placement(p.placement);
    piece["print_placement"] = p.mirrorOf.empty() ? placement(p.printPlacement) : json(nullptr);
    piece["area_mm2"] = round6(p.areaMm2);
    piece["grain"] = point(p.grain);
    piece["grain_turn_deg"] = p.grainTurnDeg;
    if (pattern.compensationRound > 0) piece["stuffing_shrink"] = round9(p.stuffingShrink);
    piece["label_at"] = point(p.labelAt);
    pieces.push_back(piece);
  }
  j["pieces"] = pieces;
  json seams = json::array();
  for (const auto& s : pattern.seams) {
    json seam;
    seam["id"] = s.id;
    seam["type"] = s.type;
    seam["length_3d"] = round6(s.length3d);
    json sides = json::array();
    for (const auto& side : s.sides) {
      json notches = json::array();
      for (const auto& n : side.notches)
        notches.push_back({{"seam_arc", round6(n.seamArc)}, {"side_arc", round6(n.sideArc)},
                           {"at", point(n.at)}, {"outward", point(n.outward)}});
      sides.push_back({{"piece", pattern.pieces[side.piece].id},
                       {"outline_from", side.outlineFrom},
                       {"outline_to", side.outlineTo},
                       {"length_2d", round6(side.length2d)},
                       {"reversed", side.reversed},
                       {"label_at", point(side.labelAt)},
                       {"notches", notches}});
    }
    seam["sides"] = sides;
    seams.push_back(seam);
  }
  j["seams"] = seams;
  const PatternLayoutInfo& l = pattern.layout;
  j["layout"] = {{"size_mm", round6(l.sizeMm)}, {"height_mm", round6(l.heightMm)},
                 {"allowance_mm", round6(l.allowanceMm)}, {"notch_spacing_mm", round6(l.notchSpacingMm)},
                 {"grain_axis", point(l.grainAxis)},
                 {"fabric_width_mm", round6(l.fabricWidthMm)}, {"fabric_length_mm", round6(l.fabricLengthMm)},
                 {"fabric_use", round6(l.fabricUse)}, {"rotations", nameOf(kNestRotations, l.rotations)},
                 {"print_width_mm", round6(l.printWidthMm)}, {"print_height_mm", round6(l.printHeightMm)}};
  json order = json::array();
  for (const auto& step : pattern.sewingOrder) order.push_back({{"seam", pattern.seams[step.seam].id}, {"note", step.note}});
  json opening = nullptr;
  if (pattern.openingSeam >= 0)
    opening = {{"seam", pattern.seams[pattern.openingSeam].id},
               {"from_mm", round6(pattern.openingFromMm)},
               {"to_mm", round6(pattern.openingToMm)}};
  if (pattern.compensationRound > 0)
    j["stuffing_compensation"] = {{"round", pattern.compensationRound},
                                  {"fabric", pattern.compensationFabric},
                                  {"pressure_pa", round6(pattern.compensationPressurePa)}};
  j["sewing"] = {{"order", order}, {"opening", opening}, {"estimated_minutes", std::round(pattern.sewingMinutes)}};
  json metrics = {{"pieces", static_cast<int>(pattern.pieces.size())},
                  {"max_area_change", round6(pattern.maxAreaChange)},
                  {"max_seam_mismatch", round6(pattern.maxSeamMismatch)},
                  {"seam_length_mm", round6(pattern.seamLengthMm)},
                  {"mean_seam_w", round6(pattern.meanSeamCost)},
                  {"seam_zigzag_ratio", round6(pattern.zigZagRatio)},
                  {"candidate_zigzag_ratio", round6(pattern.candidateZigZagRatio)},
                  {"method", nameOf(kSeamMethods, pattern.method)},
                  {"flattener", nameOf(kFlatteners, pattern.flattener)},
                  {"max_deformation_rate", round6(pattern.maxDeformationRate)},
                  {"mean_deformation_rate", round6(pattern.meanDeformationRate)}};
  if (pattern.flattener == Flattener::MassSpring) metrics["mass_spring_kept"] = pattern.massSpringKept;
  const MakerFigures& m = pattern.maker;
  metrics["maker"] = {{"q_mean", round6(m.meanQ)},
                      {"q_min", round6(m.minQ)},
                      {"turning_mean", round6(m.meanTurning)},
                      {"turning_max", round6(m.maxTurning)},
                      {"mirrored_share", round6(m.mirroredShare)},
                      {"self_symmetric_share", round6(m.selfSymmetricShare)},
                      {"narrow_pieces", m.narrowPieces},
                      {"pieces", static_cast<int>(pattern.pieces.size())},
                      {"drawings", m.drawings},
                      {"seam_length_mm", round6(pattern.seamLengthMm)},
                      {"stretch_along_p99", round6(m.stretchAlong)},
                      {"stretch_across_p99", round6(m.stretchAcross)}};
  if (!pattern.seconds.empty()) {
    json seconds = json::object();
    for (const auto& [stage, t] : pattern.seconds) seconds[stage] = std::round(t * 1e3) / 1e3;
    metrics["seconds"] = seconds;
  }
  j["metrics"] = metrics;
  if (!pattern.templates.empty()) {
    json templates = json::array();
    for (const Pattern::TemplateUse& use : pattern.templates) {
      json best = json::array();
      for (const auto& [name, scores] : use.best)
        best.push_back({{"template", name}, {"shape", round6(scores[0])}, {"structure", round6(scores[1])}});
      json entry = {{"part", use.part}, {"template", use.chosen}, {"best", best}};
      if (!use.note.empty()) entry["note"] = use.note;
      templates.push_back(entry);
    }
    j["templates"] = templates;
  }
  return j.dump(1) + "\n";
}

}  // namespace plush
