#include "seams/SegmentationParts.h"

#include "mesh/SurfaceMeshConversion.h"
#include "parts/PartRegions.h"

// CGAL's default graph cut for the segmentation is the bundled MaxFlow
// code, which reads uninitialised memory (valgrind, in process_sink_orphan):
// its parts could depend on what the heap held. The Boost adjacency-list
// alpha expansion gives the same kind of cut from initialised data only.
#define CGAL_DO_NOT_USE_BOYKOV_KOLMOGOROV_MAXFLOW_SOFTWARE
#include <CGAL/mesh_segmentation.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <vector>

// Determinism (CGAL 5.5.1): the SDF rays follow a fixed Vogel (golden-angle)
// disk pattern and the k-means / EM clustering use their own CGAL::Random
// with a fixed seed, so nothing reads CGAL's process-wide default random;
// seeding it here would only disturb other users of it. The result is a
// function of the mesh (including vertex and face order), the options, the
// CGAL version and the floating-point code the compiler generated.

namespace plush {
namespace {

using Face = SurfaceMesh::Face_index;
using SdfMap = SurfaceMesh::Property_map<Face, double>;

// CGAL::sdf_values (cone 2pi/3, 25 rays, postprocessed) with its rays cast on
// `threads` threads: each face's value is computed alone from the AABB tree
// (read only once built), so the values are CGAL's, byte for byte, for any
// count; the smoothing and normalisation then run as sdf_values runs them.
std::pair<double, double> sdfValues(const SurfaceMesh& sm, SdfMap sdf, int threads) {
  using Points = SurfaceMesh::Property_map<SurfaceMesh::Vertex_index, SurfaceMesh::Point>;
  using Kernel = CGAL::Kernel_traits<SurfaceMesh::Point>::Kernel;
  const CGAL::internal::SDF_calculation<SurfaceMesh, Points, Kernel, true> rays(sm, sm.points(), false, true, Kernel());
  const std::vector<Face> faces(sm.faces().begin(), sm.faces().end());
  const std::size_t n = faces.size();
  const int count = static_cast<int>(std::clamp<std::size_t>(
      threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency()), 1,
      std::max<std::size_t>(1, n / 1000)));
  std::vector<std::exception_ptr> failures(count);
  std::vector<std::thread> pool;
  for (int t = 0; t < count; ++t)
    pool.emplace_back([&, t] {
      try {
        rays.calculate_sdf_values(faces.begin() + static_cast<long>(n * t / count),
                                  faces.begin() + static_cast<long>(n * (t + 1) / count), 2.0 / 3.0 * CGAL_PI, 25, sdf);
      } catch (...) {
        failures[t] = std::current_exception();
      }
    });
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  CGAL::internal::Postprocess_sdf_values<SurfaceMesh> postprocess;
  return postprocess.postprocess<CGAL::internal::Bilateral_filtering<SurfaceMesh>>(sm, sdf);
}

void checkArguments(const TriMesh& mesh, const SegmentationOptions& options) {
  if (mesh.numTriangles() == 0) throw InvalidInput("segmentation: the mesh has no triangles");
  if (options.clusters < 1)
    throw InvalidInput("segmentation: " + std::to_string(options.clusters) + " clusters, at least 1 needed");
  if (!std::isfinite(options.smoothing) || !std::isfinite(options.minPartArea))
    throw InvalidInput("segmentation: smoothing and minPartArea must be finite");
}

// Number of SDF values that differ by more than rounding.
int distinctValues(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  int count = values.empty() ? 0 : 1;
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] - values[i - 1] > 1e-12) ++count;
  return count;
}

// Segments `sm` (the conversion of `mesh`) given its SDF values in `sdfMap`.
SegmentationParts segmentWithSdf(const TriMesh& mesh, SurfaceMesh& sm, SdfMap sdfMap,
                                 const SegmentationOptions& options) {
  const int nf = mesh.numTriangles();
  SegmentationParts result;
  result.sdf.resize(nf);
  for (int f = 0; f < nf; ++f) result.sdf[f] = sdfMap[Face(f)];
  // CGAL's k-means++ needs at least k distinct values: it reads out of bounds
  // and hangs otherwise (a regular solid's faces can all have one value).
  const int clusters = std::min(options.clusters, distinctValues(result.sdf));
  auto segmentMap = sm.add_property_map<Face, std::size_t>("f:segment", 0).first;
  try {
    CGAL::segmentation_from_sdf_values(sm, sdfMap, segmentMap, static_cast<std::size_t>(clusters),
                                       options.smoothing);
  } catch (const std::exception& e) {
    throw SolverFailure(std::string("SDF segmentation failed: ") + e.what());
  }
  std::vector<int> segment(nf);
  for (int f = 0; f < nf; ++f) segment[f] = static_cast<int>(segmentMap[Face(f)]);
  // CGAL's segments are connected already; relabelling makes it a guarantee
  // and numbers the parts by first face.
  const MeshTopology topo = buildTopology(mesh);
  const int parts = connectedRegions(topo, segment, result.facePart);
  result.parts = mergeSmallRegions(mesh, topo, options.minPartArea, parts, result.facePart);
  return result;
}

}  // namespace

SegmentationParts segmentParts(const TriMesh& mesh, const SegmentationOptions& options) {
  checkArguments(mesh, options);
  SurfaceMesh sm = toSurfaceMesh(mesh);
  const SdfMap sdfMap = sm.add_property_map<Face, double>("f:sdf", 0.0).first;
  std::pair<double, double> range;  // before the normalisation to [0, 1]
  try {
    range = sdfValues(sm, sdfMap, options.threads);
  } catch (const std::exception& e) {
    throw SolverFailure(std::string("SDF computation failed: ") + e.what());
  }
  // A constant SDF is left unnormalised by CGAL; 0 keeps it in [0, 1].
  if (range.first == range.second)
    for (auto f : sm.faces()) sdfMap[f] = 0.0;
  for (auto f : sm.faces())
    if (!std::isfinite(sdfMap[f]))
      throw SolverFailure("SDF computation gave a non-finite value on face " + std::to_string(f.idx()));
  return segmentWithSdf(mesh, sm, sdfMap, options);
}

SegmentationParts segmentPartsFromSdf(const TriMesh& mesh, const std::vector<double>& sdf,
                                      const SegmentationOptions& options) {
  checkArguments(mesh, options);
  if (static_cast<int>(sdf.size()) != mesh.numTriangles())
    throw InvalidInput("segmentation: " + std::to_string(sdf.size()) + " SDF values for " +
                       std::to_string(mesh.numTriangles()) + " triangles");
  SurfaceMesh sm = toSurfaceMesh(mesh);
  const SdfMap sdfMap = sm.add_property_map<Face, double>("f:sdf", 0.0).first;
  for (int f = 0; f < mesh.numTriangles(); ++f) {
    // The log-normalisation inside CGAL expects postprocessed values in [0, 1].
    if (!(sdf[f] >= 0.0 && sdf[f] <= 1.0))
      throw InvalidInput("segmentation: SDF value " + std::to_string(sdf[f]) + " of triangle " +
                         std::to_string(f) + " is outside [0, 1]");
    sdfMap[Face(f)] = sdf[f];
  }
  return segmentWithSdf(mesh, sm, sdfMap, options);
}

}  // namespace plush
