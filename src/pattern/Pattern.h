// Pattern: the document model of a sewing pattern, in millimetres. Every
// output (pattern.json, VTK files, later SVG/PDF/DXF) is drawn from it.
// Field meanings follow DESIGN.md section 5.
#pragma once

#include "Choices.h"
#include "seams/SeamEdit.h"

#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace plush {

struct PatternPlacement {
  int sheet = 0;
  double x = 0.0, y = 0.0;     // mm; placed = rotate(vertex, rotationDeg) + (x, y)
  double rotationDeg = 0.0;
};

struct PatternPiece {
  std::string id, name;
  std::string mirrorOf;                       // id of the piece this one is the mirror image of; empty: none
  std::vector<int> faces;                     // input face ids (of union.obj / filled.obj when the input was unioned / filled)
  std::vector<Eigen::Vector2d> vertices2d;    // mm
  std::vector<int> vertexSource;              // input vertex id (as faces), -1 for vertices added on seams
  std::vector<Eigen::Vector3d> vertices3d;    // input position * mm_per_unit
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise in 2D
  std::vector<int> triangleFaces;             // per triangle: the input face it lies in
  std::vector<int> outline;                   // piece vertex indices, counter-clockwise
  std::vector<Eigen::Vector2d> cutOutline;    // sew line offset by the allowance; empty: none yet
  PatternPlacement placement;                 // on the fabric
  PatternPlacement printPlacement;            // on the paper canvas; unused for a mirror image (not printed)
  Eigen::Vector2d grain = Eigen::Vector2d::UnitY();  // unit grain (pile) direction, piece coordinates
  double grainTurnDeg = 0.0;                  // the grain turned off the model's direction so the piece fits the fabric
  Eigen::Vector2d labelAt = Eigen::Vector2d::Zero(); // where the name and grain arrow go, inside the piece
  double areaMm2 = 0.0;                       // of the sew outline
  double areaChange = 0.0;                    // |A2D - A3D s| / (A3D s), s = stuffingShrink
  // The piece's area as cut over its area before it was compensated for
  // stuffing (pattern/StuffingCompensation.h): cut smaller to be stretched
  // back by the stuffing. 1: not compensated.
  double stuffingShrink = 1.0;
  int flippedTriangles = 0;
  // false: the joint closing left this piece open or gave an edge of it no
  // positive length; the piece's own closing stands in, so its seam sides
  // need not match (the pattern stage cuts such a piece again; never shipped).
  bool closedJointly = true;
};

/// A notch on a seam side: matching notches of the two sides of a seam have
/// the same `seamArc` and meet when the seam is sewn.
struct PatternNotch {
  double seamArc = 0.0;       // mm from the seam's start (the start of its first side, in 3D)
  double sideArc = 0.0;       // mm from this side's start along its outline
  Eigen::Vector2d at = Eigen::Vector2d::Zero();       // on the sew line, piece coordinates
  Eigen::Vector2d outward = Eigen::Vector2d::UnitX(); // unit, pointing out of the piece (into the allowance)
};

struct PatternSeamSide {
  int piece = 0;              // index into Pattern::pieces
  int outlineFrom = 0;        // outline index of the side's first vertex
  int outlineTo = 0;          // outline index of its last vertex (the side runs forward, wrapping)
  double length2d = 0.0;      // mm
  bool reversed = false;      // runs against the seam's direction (seamArc = length - sideArc)
  std::vector<PatternNotch> notches;  // by sideArc
  Eigen::Vector2d labelAt = Eigen::Vector2d::Zero();  // the seam's name, inside the piece at the side's middle
};

struct PatternSeam {
  std::string id;
  std::string type;           // structural, segmentation, texture, dart
  double length3d = 0.0;      // mm
  std::vector<PatternSeamSide> sides;
};

/// A dart whose two sides meet at its tip (a V cut into one piece): the index
/// of the side that runs into the tip. -1 for any other seam, including one
/// that sews a piece to itself elsewhere along its outline (closing a tube).
inline int dartSideIntoTip(const PatternSeam& seam) {
  if (seam.sides.size() != 2 || seam.sides[0].piece != seam.sides[1].piece) return -1;
  const bool intoA = seam.sides[0].outlineTo == seam.sides[1].outlineFrom;
  const bool intoB = seam.sides[1].outlineTo == seam.sides[0].outlineFrom;
  return intoA == intoB ? -1 : intoA ? 0 : 1;
}

/// One step of the sewing order: sew `seam` (index into Pattern::seams).
struct SewingStep {
  int seam = 0;
  std::string note;           // "dart", "joins P2 to P5", "leave the opening for stuffing ..."
};

/// Where the pieces went: the fabric and the paper canvas.
struct PatternLayoutInfo {
  double sizeMm = 0.0, heightMm = 0.0;               // largest extent and height along up of the sewn toy
  double fabricWidthMm = 0.0, fabricLengthMm = 0.0;  // length: yardage needed
  double fabricUse = 0.0;                            // area of the cut pieces / width * length
  NestRotations rotations = NestRotations::Fixed;    // every grain arrow down the fabric, steps of 90 or of 15 degrees
  double printWidthMm = 0.0, printHeightMm = 0.0;    // the canvas of printDrawing
  double allowanceMm = 0.0, notchSpacingMm = 0.0;
  Eigen::Vector3d grainAxis = -Eigen::Vector3d::UnitY();  // model direction the grain arrows follow
};

/// What a plush maker judges the pattern by (pattern/MakerMetrics.h).
struct MakerFigures {
  double meanQ = 0.0, minQ = 0.0;              // area-weighted mean and smallest over the pieces
  double meanTurning = 0.0, maxTurning = 0.0;  // area-weighted mean and largest
  double mirroredShare = 0.0;                  // of the area, in pieces with a mirror twin
  double selfSymmetricShare = 0.0;             // of the area, in pieces symmetric themselves (and not twins)
  int narrowPieces = 0;                        // too narrow to sew (pattern/NarrowPieces.h)
  int drawings = 0;                            // pieces drawn on the sheets: a mirror pair is one
  double stretchAlong = 0.0, stretchAcross = 0.0;  // the fabric's strain, 99th percentile by area
};

struct Pattern {
  std::string meshName;   // the surface its faces refer to ("source"/"mesh")
  std::string modelName;  // the file the user gave, for the sheets' titles (empty: meshName)
  int inputVertices = 0, inputFaces = 0;
  double mmPerUnit = 1.0;
  // When the input was wrapped (mesh/AlphaWrap): alpha, offset, deviation
  // (shares of the diagonal) and pieces left out, written in "source"/"wrap".
  std::map<std::string, double> wrap;
  std::map<std::string, double> parameters;   // written as numbers in "parameters"
  std::vector<PatternPiece> pieces;
  std::vector<PatternSeam> seams;
  double maxAreaChange = 0.0, maxSeamMismatch = 0.0, seamLengthMm = 0.0;
  // Compensated for stuffing: the round kept (0: not compensated), and the
  // fabric and pressure it was compensated for.
  int compensationRound = 0;
  std::string compensationFabric;
  double compensationPressurePa = 0.0;
  double meanSeamCost = 0.0;                  // length-weighted mean W along the seams
  // Zig-zag: seam length over the length of the same seams pulled taut on
  // the surface, for the candidates as found on the mesh edges (before
  // smoothing) and for the seams shipped (after).
  double candidateZigZagRatio = 1.0, zigZagRatio = 1.0;
  // The flattener ("length-preserving" or "mass-spring") and its edge-length
  // deformation rate, sum |l2D - l3D| / sum l3D over a piece's edges: the
  // largest and the mean over the pieces; pieces the mass-spring model left
  // as the length-preserving flattener gave them (it did not converge).
  SeamMethod method = SeamMethod::Appearance;
  Flattener flattener = Flattener::LengthPreserving;
  double maxDeformationRate = 0.0, meanDeformationRate = 0.0;
  int massSpringKept = 0;
  // The template method: per part, the template used and the four best.
  struct TemplateUse {
    int part = 0;
    std::string chosen;                 // empty: none (the note says why)
    std::string note;
    std::vector<std::pair<std::string, std::array<double, 2>>> best;  // name, (shape, structure)
  };
  std::vector<TemplateUse> templates;
  PatternLayoutInfo layout;
  std::vector<SewingStep> sewingOrder;
  int openingSeam = -1;                       // seam left partly open for stuffing; -1: none
  double openingFromMm = 0.0, openingToMm = 0.0;  // seamArc range of the opening
  double sewingMinutes = 0.0;                 // estimate from the seam length and the seam count
  std::map<std::string, double> seconds;      // per stage; empty: left out of the JSON
  std::vector<SeamEditOutcome> seamEdits;     // the seam edits by hand and what became of them
  MakerFigures maker;                         // set by the layout
};

}  // namespace plush
