#include "cdsp/solver/remesh_choice.h"

#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/shape_sanity.h"

namespace cdsp {

bool WorthRemeshing(const Mesh& input, const ReconstructionReport& first) {
  return first.stalled_by_triangles &&
         SmallestAngleDegrees(input) < kPoorMeshAngleDegrees;
}

namespace {

bool Frayed(const ReconstructionReport& r) {
  return r.new_crease_share > kCreaseShareLimit;
}

}  // namespace

bool KeepRemeshed(const ReconstructionReport& first,
                  const ReconstructionReport& remeshed) {
  return remeshed.sigma >= first.sigma && (Frayed(first) || !Frayed(remeshed));
}

}  // namespace cdsp
