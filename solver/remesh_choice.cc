#include "cdsp/solver/remesh_choice.h"

#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/shape_sanity.h"

namespace cdsp {

bool WorthRemeshing(const Mesh& input, const ReconstructionReport& first) {
  return first.stalled_by_triangles &&
         SmallestAngleDegrees(input) < kPoorMeshAngleDegrees;
}

bool KeepRemeshed(const ReconstructionReport& first,
                  const ReconstructionReport& remeshed) {
  const bool frayed = remeshed.new_crease_share > kCreaseShareLimit;
  return remeshed.sigma >= first.sigma &&
         (!frayed ||
          remeshed.flagged_vertices.size() <= first.flagged_vertices.size());
}

}  // namespace cdsp
