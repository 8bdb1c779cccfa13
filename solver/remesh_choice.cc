#include "cdsp/solver/remesh_choice.h"

#include "cdsp/core/mesh_geometry.h"

namespace cdsp {

bool WorthRemeshing(const Mesh& input, const ReconstructionReport& first) {
  return first.stalled_by_triangles &&
         SmallestAngleDegrees(input) < kPoorMeshAngleDegrees;
}

bool KeepRemeshed(const ReconstructionReport& first,
                  const ReconstructionReport& remeshed) {
  return remeshed.sigma >= first.sigma &&
         remeshed.flagged_vertices.size() <= first.flagged_vertices.size();
}

}  // namespace cdsp
