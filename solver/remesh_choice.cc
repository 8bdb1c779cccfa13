#include "cdsp/solver/remesh_choice.h"

#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/shape_sanity.h"

namespace cdsp {

namespace {

bool Frayed(const ReconstructionReport& r) {
  return r.new_crease_share > kCreaseShareLimit;
}

}  // namespace

bool WorthRemeshing(const Mesh& input, const ReconstructionReport& first) {
  return SmallestAngleDegrees(input) < kPoorMeshAngleDegrees &&
         (first.stalled_by_triangles || Frayed(first));
}

bool KeepRemeshed(const ReconstructionReport& first,
                  const ReconstructionReport& remeshed) {
  return remeshed.sigma >= first.sigma ||
         (Frayed(first) && !Frayed(remeshed) &&
          remeshed.sigma >= first.sigma - kFrayedSigmaTolerance);
}

}  // namespace cdsp
