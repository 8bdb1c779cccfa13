// Fuzz target: edit specs (solver/edit_spec.h) on a small sphere. A spec is
// refused only with cdsp's documented errors; the targets of one that is
// taken are finite where they are set, one field per scale.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/edit_table.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/solver/edit_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  static const cdsp::Mesh sphere = cdsp::Icosphere(2, 1).mesh;
  static const cdsp::MeshTopology topology = cdsp::BuildTopology(sphere);
  static const double one_ring = cdsp::AverageOneRingRadius(sphere, topology);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const cdsp::RegionReach reach :
       {cdsp::RegionReach::kEuclidean, cdsp::RegionReach::kGeodesic}) {
    cdsp::MultiScaleTargets targets;
    try {
      targets = cdsp::TargetsFromSpec(
          text,
          {sphere, topology, one_ring, cdsp::PrincipalRule::kTangentPlane,
           reach},
          "spec.json");
    } catch (const cdsp::InvalidInputError&) {
      return 0;  // refused with a message
    }
    if (targets.empty()) std::abort();
    for (const cdsp::TargetField& t : targets) {
      if (t.size() != sphere.num_vertices() || !(t.radius >= 0)) std::abort();
      for (int v = 0; v < t.size(); ++v) {
        if ((t.mask[v] & cdsp::kTargetK1) && !std::isfinite(t.k1[v]))
          std::abort();
        if ((t.mask[v] & cdsp::kTargetK2) && !std::isfinite(t.k2[v]))
          std::abort();
      }
    }
  }
  return 0;
}
