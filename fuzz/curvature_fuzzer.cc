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
#include "cdsp/curvature/edit_table.h"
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
  // Every edit of the table on the finest scale, each from the original
  // targets, with its defaults (a bound at ±1, so that clamping acts).
  const cdsp::EditContext context{mesh, topology, one_ring};
  for (const cdsp::EditDefinition& edit : cdsp::EditDefinitions()) {
    cdsp::EditRequest request;
    request.name = edit.name;
    for (const std::string& name : edit.parameters) {
      const cdsp::EditParameter& p = *cdsp::FindEditParameter(name);
      if (p.kind == cdsp::EditValueKind::kBound)
        request.values[name] = p.default_value < 0 ? -1 : 1;
    }
    cdsp::TargetField targets = cdsp::TargetsFromField(fields[0]);
    try {
      cdsp::ApplyEdit(request, context, targets);
    } catch (const cdsp::Error&) {
      continue;  // refused with a message (a degenerate coarse region)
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
