// Fuzz target: curvatures and every edit, on any OFF mesh that survives
// validation. Meshes are refused only with cdsp's documented errors; the
// fields and targets that come out must be finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/curvature/score.h"
#include "cdsp/io/mesh_io.h"

namespace {

constexpr int kMaxVertices = 3000;  // keeps one input well under a second

void RequireFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  cdsp::Mesh mesh;
  cdsp::MeshTopology topology;
  std::vector<cdsp::CurvatureField> fields;
  double one_ring = 0;
  try {
    mesh = cdsp::ParseMesh(
        "input.off",
        std::string_view(reinterpret_cast<const char*>(data), size));
    if (mesh.num_vertices() > kMaxVertices) return 0;
    topology = cdsp::BuildTopology(mesh);
    one_ring = cdsp::AverageOneRingRadius(mesh, topology);
    for (const double scale : {0.0, 2.0})
      fields.push_back(cdsp::ComputeCurvatureField(
          mesh, topology,
          cdsp::BuildRegions(mesh, topology, scale * one_ring)));
  } catch (const cdsp::Error&) {
    return 0;  // refused with a message
  }
  for (const cdsp::CurvatureField& field : fields) {
    RequireFinite(field.k1);
    RequireFinite(field.k2);
    RequireFinite(field.area);
  }
  // Every edit on the finest scale, each from the original targets.
  const cdsp::RegionSet neighbourhoods =
      cdsp::BuildRegions(mesh, topology, 4 * one_ring);
  for (int edit = 0; edit < 8; ++edit) {
    cdsp::TargetField targets = cdsp::TargetsFromField(fields[0]);
    switch (edit) {
      case 0:
        cdsp::ScaleCurvature(targets, 2);
        break;
      case 1:
        cdsp::SetCurvature(targets, 1.5);
        break;
      case 2:
        cdsp::NegateCurvature(targets);
        break;
      case 3:
        cdsp::ClampCurvature(targets, -1, 1);
        break;
      case 4:
        cdsp::EnhanceFeatures(targets, 0.5);
        break;
      case 5:
        cdsp::SetFromField(targets, fields[1]);
        break;
      case 6:
        cdsp::LaplacianSmoothing(targets, topology, 3);
        break;
      case 7: {
        cdsp::BilateralOptions options;
        options.spatial_sigma = 2 * one_ring;
        options.range_sigma = 1;
        options.iterations = 2;
        cdsp::BilateralFilter(targets, mesh, neighbourhoods, options);
        break;
      }
    }
    RequireFinite(targets.k1);
    RequireFinite(targets.k2);
    const cdsp::Score score =
        cdsp::ComputeScore({targets}, {fields[0]}, {fields[0]}, fields[0].area);
    // The original shape achieves nothing of an edit: σ = 0, or 1 when the
    // edit left the curvatures as they were.
    const double sigma = score.overall.sigma();
    if (!(sigma == 0 || sigma == 1)) std::abort();
  }
  return 0;
}
