// The template method's seams on a whole model (the data-driven paper's
// sections 5.2 and 5.3): every part is componentized, matched to the most
// similar template of the library (or the one the user picked), and the
// template's seams are mapped onto the component through the two spheres,
// then onto the model (the component's own faces are the model's), and
// traced along the model's edges inside the part. Seam ends that stop short
// of the part's border or of another seam of the part are joined to it, so
// the seams and the part boundaries (the structure lines) make one network.
#pragma once

#include "mesh/MeshTopology.h"
#include "templates/ComponentDescriptor.h"
#include "templates/SeamTemplate.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace plush {

/// The library with what retrieval and mapping need, computed once.
struct TemplateLibrary {
  std::vector<SeamTemplate> templates;
  std::vector<ComponentDescriptor> descriptors;
  std::vector<std::vector<Eigen::Vector3d>> spheres;  // per template: its sphere, per vertex
};

/// Descriptors and spheres for `templates`. Throws SolverFailure when a
/// template cannot be mapped to the sphere one-to-one.
TemplateLibrary indexTemplates(std::vector<SeamTemplate> templates);

/// The library in `directory` (empty: the shipped one), read and indexed
/// once per process and directory. Throws InvalidInput as readTemplateLibrary.
std::shared_ptr<const TemplateLibrary> loadTemplateLibrary(const std::string& directory);

/// The structure lines of a component (the border of its own faces) as
/// point loops, as describeComponent takes them.
std::vector<std::vector<Eigen::Vector3d>> linePoints(const TriMesh& mesh, const std::vector<std::vector<int>>& loops);

struct PartTemplate {
  int part = 0;                     // the face label of the part
  double areaFraction = 0.0;        // of the model's surface
  std::vector<TemplateMatch> best;  // the four best templates, best first
  int chosen = -1;                  // template index used (-1: none)
  int seamEdges = 0;                // model edges the mapped seams took
  std::string note;                 // why no seams ("too small", "not genus 0", ...), or empty
};

struct TemplateSeamResult {
  std::vector<std::uint8_t> edgeKinds;  // kTemplate on the mapped seams' edges (per topology edge)
  std::vector<PartTemplate> parts;      // per component, in componentize's order
};

struct TemplateSeamOptions {
  double minAreaFraction = 0.003;       // smaller parts get no template (they are one piece or are cut)
  std::map<int, std::string> choices;   // part label -> template name, instead of the best
  // Seam ends within this share of the part's radius (or 4 mean edges) of
  // the part's border or of another of its seams are joined to it.
  double joinDistance = 0.25;
};

/// `facePart`: per triangle, the part (modelParts). Throws InvalidInput for
/// a choice naming a template that does not exist.
TemplateSeamResult templateSeams(const TriMesh& mesh, const MeshTopology& topo, const std::vector<int>& facePart,
                                 const TemplateLibrary& library, const TemplateSeamOptions& options = {});

}  // namespace plush
