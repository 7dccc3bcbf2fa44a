// Prepare: the first stage. Checks a mesh as read, refuses it with a clear
// message or repairs what may be repaired, orients it outward and normalises it.
#pragma once

#include "mesh/AlphaWrap.h"
#include "mesh/MeshCheck.h"
#include "mesh/MeshRepair.h"
#include "Choices.h"
#include "mesh/Normalize.h"
#include "mesh/SymmetricSurface.h"
#include "mesh/TriMesh.h"

#include <optional>

#include <string>

namespace plush {

struct PrepareOptions {
  bool fillHoles = false;               // close open boundaries instead of refusing them
  bool checkSelfIntersections = true;
  // A model of several closed components (a component-based model, as toy
  // designers build them) is unioned into one watertight surface, each
  // face labelled with its component, instead of being refused.
  bool unionComponents = true;
  // Any triangle soup (holes, non-manifold, degenerate or overlapping
  // faces, several parts) is wrapped into one closed surface
  // (mesh/AlphaWrap) instead of being checked, unioned or filled.
  bool wrap = false;
  WrapOptions wrapOptions;
  // A model with a mirror plane (as the centre seams find one: Bilateral,
  // only a plane clearly better than the others) is made exactly symmetric
  // about it (mesh/SymmetricSurface), so that its pattern can be.
  CentreSeamMode mirror = CentreSeamMode::Off;
};

struct PreparedMesh {
  TriMesh mesh;                  // oriented outward, unit diagonal, sourceFace/sourceVertex kept (after hole filling: filled*'s)
  NormalizeTransform transform;  // from input coordinates to mesh coordinates
  MeshCheckReport report;        // the check of the input as read
  HoleFillResult holes;
  int flippedTriangles = 0;
  int droppedVertices = 0;       // unreferenced input vertices
  // With unionComponents, when the input had several closed components:
  // their union in input coordinates (what the pattern refers to: its
  // faces are sourceFace and its FaceLabel the component), and how many.
  TriMesh unionMesh;
  int unitedComponents = 0;
  // With fillHoles, when holes were closed: the closed surface in input
  // coordinates, the input's (or the union's) vertices and faces (turned
  // outward), then the patches' (what the pattern refers to, as filled.obj:
  // the patches' faces and vertices number on from the input's; see
  // describeFilledSurface in Prepare.cpp for inputs whose ids cannot).
  // With wrap: the wrapped surface in input coordinates, oriented outward
  // (what the pattern refers to, as wrapped.obj, unless it is then made
  // symmetric), and what the wrap did.
  TriMesh wrapped;
  std::optional<WrapFigures> wrap;
  std::vector<Eigen::Vector3d> filledPositions;
  std::vector<std::vector<int>> filledFaces;
  // With `mirror`, when the model has a plane: its residual (mean mirror
  // error over the diagonal), the planes as good as it, and, when the
  // surface was made symmetric, its numbering (mesh is then that surface,
  // normalised as the input was; filledPositions/filledFaces hold it in
  // input coordinates, the faces as polygons), else why not.
  double mirrorResidual = 0.0;
  int mirrorPlanes = 0;
  std::optional<MirrorSymmetry> symmetry;
  std::string symmetryRefusal;
  // The surface the pattern refers to when it is not the input (or the
  // union): "filled.obj", "symmetric.obj", or empty.
  std::string surfaceFile;
};

/// Whether a prepared mesh was made symmetric, in a sentence for a user:
/// "mirror-symmetric: ...", "the model has a mirror plane ... but is
/// patterned as it is: ...", or empty (no plane made symmetric or refused).
std::string describeSymmetry(bool symmetric, double residual, const std::string& refusal);

/// Input: a mesh as read (sourceFace may be empty: then 0..F-1).
/// Output: see PreparedMesh. Throws InvalidInput with report.refusal() when
/// the check finds a fatal problem; `sourceName` is the file name in messages.
PreparedMesh prepareMesh(const TriMesh& input, const std::string& sourceName,
                         const PrepareOptions& options = {});

}  // namespace plush
