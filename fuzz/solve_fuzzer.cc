// Fuzz target: a two-iteration reconstruction (κ → κ/2) on any small OFF
// mesh that survives validation, with the boundary fixed. The solve may
// refuse (InvalidInputError) or fail (SolverError); when it returns, the
// shape is finite and σ at most 1. Only cdsp::Error is caught on purpose:
// the library's contract is that nothing else escapes it, so any other
// exception (a std::runtime_error from a dependency, say) ends the run as a
// finding.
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
#include "cdsp/io/mesh_io.h"
#include "cdsp/solver/reconstruction.h"

namespace {
constexpr int kMaxVertices = 300;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  try {
    const cdsp::Mesh mesh = cdsp::ParseMesh(
        "input.off",
        std::string_view(reinterpret_cast<const char*>(data), size));
    if (mesh.num_vertices() > kMaxVertices) return 0;
    const cdsp::MeshTopology topology = cdsp::BuildTopology(mesh);
    cdsp::TargetField targets = cdsp::MeshCurvatureTargets(mesh);
    cdsp::ScaleCurvature(targets, 0.5);
    std::vector<bool> fixed(mesh.num_vertices(), false);
    for (int v = 0; v < mesh.num_vertices(); ++v)
      fixed[v] = topology.boundary_vertex[v];
    cdsp::ReconstructionOptions options;
    options.max_outer_iterations = 1;
    options.max_lm_iterations = 2;
    options.threads = 1;
    const cdsp::ReconstructionResult result =
        cdsp::Reconstruct(mesh, {targets}, fixed, options);
    for (double x : result.mesh.positions)
      if (!std::isfinite(x)) std::abort();
    if (!(result.report.sigma <= 1)) std::abort();
  } catch (const cdsp::Error&) {
    // refused or failed with a message
  }
  return 0;
}
