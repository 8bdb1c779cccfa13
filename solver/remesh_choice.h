#ifndef CDSP_SOLVER_REMESH_CHOICE_H_
#define CDSP_SOLVER_REMESH_CHOICE_H_

// When a solve runs again on a remeshed copy of its input, and which of the
// two results a user keeps (docs/solver.md, "Poor meshes"): the rule of
// cdsp_edit --remesh=auto, for any front end.

#include "cdsp/core/mesh.h"
#include "cdsp/solver/reconstruction.h"

namespace cdsp {

/// An input with a corner this thin (degrees: the sliver angle, where the
/// angle barrier's wall sits) has slivers a solve may stall on. The scans
/// of docs/solver.md have corners under 1°; dino after three √3 steps
/// (106k vertices, smallest corner 1.7°) stalled at σ 0.33 and reached
/// 0.99 on its copy.
inline constexpr double kPoorMeshAngleDegrees = kSliverAngleDegrees;

/// Whether `first`, a solve of `input`, is worth solving again on a
/// remeshed copy: `input` has a corner under kPoorMeshAngleDegrees, and the
/// solve stalled by its triangles (stalled_by_triangles). A result that
/// frayed is not: on the camel's `cross_scale` the copy's result had a
/// higher σ and fewer new creases, and a close-up showed its thin tail
/// knotted into lumps no figure of the report sees.
bool WorthRemeshing(const Mesh& input, const ReconstructionReport& first);

/// Whether the copy's result (`remeshed`) is kept over `first`: its σ is
/// as high, and it does not fray (new creases on more than
/// kCreaseShareLimit of the edges) or the shape sanity flags no more of its
/// vertices than of `first`'s. The 10k dragon's `bilateral` rose from σ
/// 0.62 to 0.94 on its copy, grown into blades (new creases on 0.74 % of
/// the edges, 289 flagged vertices against 230); the copies a close-up
/// showed clean had creases on at most 0.02 %, but more flagged vertices
/// (0–12) than stalled results that had barely moved (0).
bool KeepRemeshed(const ReconstructionReport& first,
                  const ReconstructionReport& remeshed);

}  // namespace cdsp

#endif  // CDSP_SOLVER_REMESH_CHOICE_H_
