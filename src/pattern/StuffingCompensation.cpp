#include "pattern/StuffingCompensation.h"

#include "flatten/Distortion.h"
#include "flatten/MassSpringFlattening.h"
#include "flatten/OverlapCheck.h"
#include "mesh/Errors.h"
#include "pattern/MirrorPattern.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace plush {
namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edgeKey(int a, int b) { return std::minmax(a, b); }

// Walks a seam side's outline edges: f(k) for outline position k, the edge k -> k + 1.
template <typename F>
void forSideEdges(const Pattern& pattern, const PatternSeamSide& side, F f) {
  const int n = static_cast<int>(pattern.pieces[side.piece].outline.size());
  int k = side.outlineFrom;
  do {
    f(k);
    k = (k + 1) % n;
  } while (k != side.outlineTo);
}

double sideLength2d(const Pattern& pattern, const PatternSeamSide& side) {
  const PatternPiece& piece = pattern.pieces[side.piece];
  const int n = static_cast<int>(piece.outline.size());
  double length = 0;
  forSideEdges(pattern, side, [&](int k) {
    length += (piece.vertices2d[piece.outline[(k + 1) % n]] - piece.vertices2d[piece.outline[k]]).norm();
  });
  return length;
}

StuffedToy stuff(const Pattern& pattern, const std::string& source, const Fabric& fabric, double pressurePa,
                 const SolveOptions& solve, StuffedRound& round) {
  StuffedToy toy = stuffPattern(pattern, source, fabric, pressurePa, solve);
  round.metrics = toy.metrics;
  round.converged = toy.solve.converged;
  round.newtonSteps = toy.solve.iterations;
  return toy;
}

// A seam side along the seam: at each of its vertices the share u of the
// side's 3D length from the seam's start (the first side's start; the second
// side runs the other way) and the wanted flat length up to there, both
// rising with u. Both sides cut to the mean of their two profiles put every
// point of the seam at the same flat arc length on either side, so that the
// notches still meet on the toy.
struct SideProfile {
  std::vector<double> u, wanted;  // per vertex of the side, in the seam's direction
  std::vector<int> positions;     // per edge: its outline position (edge e runs from vertex e to e + 1 in u)
  double at(double share) const {
    const auto it = std::upper_bound(u.begin(), u.end(), share);
    if (it == u.begin()) return wanted.front();
    if (it == u.end()) return wanted.back();
    const std::size_t k = static_cast<std::size_t>(it - u.begin());
    const double span = u[k] - u[k - 1];
    return span > 0 ? wanted[k - 1] + (wanted[k] - wanted[k - 1]) * (share - u[k - 1]) / span : wanted[k];
  }
};

SideProfile sideProfile(const Pattern& pattern, const PatternSeamSide& side, const std::vector<Eigen::VectorXd>& boundary,
                        bool reversed) {
  const PatternPiece& piece = pattern.pieces[side.piece];
  const int n = static_cast<int>(piece.outline.size());
  SideProfile profile;
  std::vector<double> arc{0.0}, wanted{0.0};
  forSideEdges(pattern, side, [&](int k) {
    arc.push_back(arc.back() + (piece.vertices3d[piece.outline[(k + 1) % n]] - piece.vertices3d[piece.outline[k]]).norm());
    wanted.push_back(wanted.back() + boundary[side.piece][k]);
    profile.positions.push_back(k);
  });
  for (std::size_t i = 0; i < arc.size(); ++i) {
    profile.u.push_back(arc.back() > 0 ? arc[i] / arc.back() : 0.0);
    profile.wanted.push_back(wanted[i]);
  }
  if (reversed) {
    std::reverse(profile.u.begin(), profile.u.end());
    std::reverse(profile.wanted.begin(), profile.wanted.end());
    std::reverse(profile.positions.begin(), profile.positions.end());
    for (double& x : profile.u) x = 1.0 - x;
    for (double& w : profile.wanted) w = wanted.back() - w;
  }
  return profile;
}

std::string whyUncuttable(const PatternPiece& piece) {
  if (piece.flippedTriangles > 0) return std::to_string(piece.flippedTriangles) + " flipped triangles";
  std::vector<Eigen::Vector2d> outline;
  for (int v : piece.outline) outline.push_back(piece.vertices2d[v]);
  return isSimplePolygon(outline) ? "" : "an outline that crosses itself";
}

}  // namespace

Pattern compensatedPieces(const Pattern& pattern, const StuffedToy& stuffed, const std::vector<double>& strength,
                          std::vector<std::string>* uncuttable) {
  if (uncuttable) uncuttable->assign(pattern.pieces.size(), "");
  Pattern out = pattern;
  // The wanted flat length of every edge of every piece.
  std::vector<std::map<EdgeKey, double>> wanted(pattern.pieces.size());
  for (std::size_t p = 0; p < pattern.pieces.size(); ++p) {
    const PatternPiece& piece = pattern.pieces[p];
    const std::vector<int>& sewn = stuffed.surface.pieceVertex[p];
    for (const auto& t : piece.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        const double cut = (piece.vertices2d[a] - piece.vertices2d[b]).norm();
        const double model = (piece.vertices3d[a] - piece.vertices3d[b]).norm();
        const double made = (stuffed.stuffed[sewn[a]] - stuffed.stuffed[sewn[b]]).norm();
        const double power = strength.empty() ? 1.0 : strength[p];
        wanted[p][edgeKey(a, b)] = made > 0 && model > 0 ? cut * std::pow(model / made, power) : cut;
      }
  }
  // Boundary lengths, per outline position; both sides of a seam cut to the
  // mean of their two profiles along it (SideProfile).
  std::vector<Eigen::VectorXd> boundary(pattern.pieces.size());
  for (std::size_t p = 0; p < pattern.pieces.size(); ++p) {
    const auto& outline = pattern.pieces[p].outline;
    const int n = static_cast<int>(outline.size());
    boundary[p].resize(n);
    for (int k = 0; k < n; ++k) boundary[p][k] = wanted[p].at(edgeKey(outline[k], outline[(k + 1) % n]));
  }
  for (const PatternSeam& seam : pattern.seams) {
    if (seam.sides.size() != 2) continue;
    const std::array<SideProfile, 2> profile = {sideProfile(pattern, seam.sides[0], boundary, false),
                                                sideProfile(pattern, seam.sides[1], boundary, true)};
    const auto wantedTo = [&](double u) { return 0.5 * (profile[0].at(u) + profile[1].at(u)); };
    for (int s = 0; s < 2; ++s) {
      const SideProfile& side = profile[s];
      for (std::size_t e = 0; e < side.positions.size(); ++e)
        boundary[seam.sides[s].piece][side.positions[e]] = std::abs(wantedTo(side.u[e + 1]) - wantedTo(side.u[e]));
    }
  }
  out.maxAreaChange = 0;
  for (std::size_t p = 0; p < out.pieces.size(); ++p) {
    PatternPiece& piece = out.pieces[p];
    TriMesh disk;
    disk.positions = piece.vertices3d;
    disk.triangles = piece.triangles;
    MassSpringOptions options;
    options.levels = 1;  // the start is close: no hierarchy needed
    const std::map<EdgeKey, double>& lengths = wanted[p];
    options.restLength = [&lengths](int a, int b) { return lengths.at(edgeKey(a, b)); };
    try {
      piece.vertices2d = flattenMassSpring(disk, piece.outline, piece.vertices2d, boundary[p], options).uv;
    } catch (const SolverFailure& e) {
      // Kept as it was; its seams' other sides changed, so it must be named.
      if (!uncuttable) throw SolverFailure("compensating " + piece.id + " for stuffing: " + e.what());
      (*uncuttable)[p] = e.what();
    }
    const double before = measureFlattening(disk, pattern.pieces[p].vertices2d).area2d;
    const FlatteningQuality q = measureFlattening(disk, piece.vertices2d);
    if (before > 0) piece.stuffingShrink *= q.area2d / before;
    const double planned = q.area3d * piece.stuffingShrink;
    piece.areaChange = planned > 0 ? std::abs(q.area2d - planned) / planned : 0.0;
    piece.flippedTriangles = q.flippedTriangles;
    out.maxAreaChange = std::max(out.maxAreaChange, piece.areaChange);
    if (uncuttable && (*uncuttable)[p].empty()) (*uncuttable)[p] = whyUncuttable(piece);
  }
  // A mirror pair stays one drawing: the stuffed toy is symmetric to its
  // solver's tolerance, so the twin's compensation is the piece's mirrored.
  remirrorTwins(out);
  out.maxSeamMismatch = 0;
  for (PatternSeam& seam : out.seams) {
    for (PatternSeamSide& side : seam.sides) side.length2d = sideLength2d(out, side);
    if (seam.sides.size() == 2) {
      const double a = seam.sides[0].length2d, b = seam.sides[1].length2d;
      out.maxSeamMismatch = std::max(out.maxSeamMismatch, std::abs(a - b) / std::max(a, b));
    }
  }
  return out;
}

StuffingCompensation compensateForStuffing(const Pattern& pattern, const std::string& source, const Fabric& fabric,
                                           double pressurePa, int rounds, const LayoutOptions& layout,
                                           const SolveOptions& solve,
                                           const std::function<void(int, const StuffedRound&)>& onRound) {
  StuffingCompensation result;
  result.pattern = pattern;
  result.rounds.emplace_back();
  result.toy = stuff(pattern, source, fabric, pressurePa, solve, result.rounds.back());
  if (onRound) onRound(0, result.rounds.back());
  Pattern current = pattern;
  StuffedToy currentToy = result.toy;
  for (int r = 1; r <= rounds; ++r) {
    // The full step first; a piece it leaves uncuttable (an outline that
    // crosses itself, a flipped triangle) takes half of its step, and so on.
    std::vector<double> strength(current.pieces.size(), 1.0);
    std::vector<std::string> uncuttable;
    Pattern next;
    std::string problem;
    for (;;) {
      next = compensatedPieces(current, currentToy, strength, &uncuttable);
      problem.clear();
      // The piece and the pieces it is sewn to: their seams' lengths are
      // the mean of both sides', so the neighbours' steps pull on it too.
      std::vector<char> halve(current.pieces.size(), 0);
      for (std::size_t p = 0; p < uncuttable.size(); ++p) {
        if (uncuttable[p].empty()) continue;
        halve[p] = 1;
        for (const PatternSeam& seam : current.seams)
          if (seam.sides.size() == 2 && (seam.sides[0].piece == static_cast<int>(p) || seam.sides[1].piece == static_cast<int>(p)))
            halve[seam.sides[0].piece] = halve[seam.sides[1].piece] = 1;
        if (strength[p] / 2 < 0.1 && problem.empty()) problem = current.pieces[p].id + " keeps " + uncuttable[p];
      }
      for (std::size_t p = 0; p < halve.size(); ++p)
        if (halve[p]) strength[p] /= 2;
      if (!problem.empty() || std::all_of(uncuttable.begin(), uncuttable.end(), [](const std::string& u) { return u.empty(); }))
        break;
    }
    if (!problem.empty()) {
      result.stoppedBecause = "round " + std::to_string(r) + " could not keep the pieces cuttable: " + problem;
      break;
    }
    current = std::move(next);
    current.compensationRound = r;
    current.compensationFabric = fabric.name;
    current.compensationPressurePa = pressurePa;
    layoutPattern(current, layout);
    result.rounds.emplace_back();
    currentToy = stuff(current, source, fabric, pressurePa, solve, result.rounds.back());
    if (onRound) onRound(r, result.rounds.back());
    const StuffedRound& kept = result.rounds[result.best];
    const StuffedRound& made = result.rounds.back();
    // A round that did not settle is no measure of its pattern.
    if (made.converged && (!kept.converged || made.metrics.meanDeviationMm < kept.metrics.meanDeviationMm)) {
      result.best = r;
      result.pattern = current;
      result.toy = currentToy;
    }
  }
  return result;
}

}  // namespace plush
