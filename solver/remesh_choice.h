#ifndef CDSP_SOLVER_REMESH_CHOICE_H_
#define CDSP_SOLVER_REMESH_CHOICE_H_

// When a solve runs again on a remeshed copy of its input, and which of the
// two results a user keeps (docs/solver.md, "Poor meshes"): the rule of
// cdsp_edit --remesh=auto, for any front end.

#include "cdsp/core/mesh.h"
#include "cdsp/solver/reconstruction.h"

namespace cdsp {

/// An input with a corner this thin (degrees) has slivers a solve may
/// stall or fray on; well-shaped triangles that stall (fine meshes with
/// sharp creases) stall remeshed too.
inline constexpr double kPoorMeshAngleDegrees = 1;

/// A copy's σ may be this far below a frayed first result's and still be
/// kept, when the copy does not fray.
inline constexpr double kFrayedSigmaTolerance = 0.03;

/// Whether `first`, a solve of `input`, is worth solving again on a
/// remeshed copy: `input` has a corner under kPoorMeshAngleDegrees, and the
/// solve stalled by its triangles (stalled_by_triangles) or frayed (new
/// creases on more than kCreaseShareLimit of the edges).
bool WorthRemeshing(const Mesh& input, const ReconstructionReport& first);

/// Whether the copy's result (`remeshed`) is kept over `first`: its σ is
/// as high, or `first` frayed, the copy did not, and the copy's σ is within
/// kFrayedSigmaTolerance.
bool KeepRemeshed(const ReconstructionReport& first,
                  const ReconstructionReport& remeshed);

}  // namespace cdsp

#endif  // CDSP_SOLVER_REMESH_CHOICE_H_
