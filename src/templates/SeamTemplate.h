// A seam template (the data-driven paper's section 5.2): a closed component
// of a toy (a head, a body, a limb, ...) with the seams a plush designer
// draws on it and the structure lines where it meets its neighbours. A new
// part is given the seams of the most similar template.
#pragma once

#include "mesh/SurfacePoint.h"
#include "mesh/TriMesh.h"

#include <string>
#include <vector>

namespace plush {

struct SeamTemplate {
  std::string name;      // "head_gusset"
  std::string category;  // "head", "body", "limb", "ear", "tail", "snout"
  std::string design;    // the design in a sentence, as the library's README gives it
  TriMesh mesh;          // the component: closed, genus 0 (its part's faces and the faired fill where neighbours were)
  std::vector<std::vector<SurfacePoint>> seams;  // polylines on the part's own faces
  std::vector<std::vector<int>> structureLines;  // loops of vertices: the border of the part's own faces
  // Its spherical parameterization (templates/SphericalMap), per vertex: made
  // once by the generator, so retrieval does not redo it on every run.
  std::vector<Eigen::Vector3d> sphere;
};

/// The library's categories, in the order of the confusion table.
const std::vector<std::string>& templateCategories();

/// Writes `library.json` (names, categories, designs, seams, structure lines),
/// per component NAME.off and its sphere NAME_sphere.off (designs on the
/// same component share them), and README.md into `directory` (created if missing).
/// Throws InvalidInput when the directory cannot be written.
void writeTemplateLibrary(const std::vector<SeamTemplate>& library, const std::string& directory);

/// Reads what writeTemplateLibrary wrote. Throws InvalidInput naming the
/// file and the problem (missing file, bad JSON, a seam point on a face that
/// does not exist, a mesh that is not closed).
std::vector<SeamTemplate> readTemplateLibrary(const std::string& directory);

/// The library shipped in resources/templates (the build's path).
std::string defaultTemplateDirectory();

}  // namespace plush
