#ifndef CDSP_EXAMPLES_EDIT_DESCRIPTION_H_
#define CDSP_EXAMPLES_EDIT_DESCRIPTION_H_

// One curvature edit described by name and parameters, as the programs take
// it from flags, spec files or their own experiment lists, and applied to a
// target field.

#include <limits>
#include <string>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_edits.h"

namespace cdsp::program {

/// "k1", "k2" or "both"; `where` names the source in the error.
Which ParseWhich(const std::string& text, const std::string& where);

/// What the edits need to know of the mesh.
struct Analysis {
  const Mesh& mesh;
  const MeshTopology& topology;
  double one_ring;  ///< AverageOneRingRadius: the unit of the edits' scales
  PrincipalRule rule =
      PrincipalRule::kTangentPlane;  ///< for fields the edits compute
};

/// One edit. `op` is scale (factor), set (value), negate, clamp (min, max),
/// enhance (lambda), cross_scale (coarse_scale, in one-ring radii),
/// bilateral (spatial_sigma in one-ring radii, range_sigma, 0 for the
/// median |H|, iterations) or laplacian (iterations).
struct EditDescription {
  std::string op;
  Which which = Which::kBoth;
  double factor = 1, value = 0;
  double min = -std::numeric_limits<double>::infinity(),
         max = std::numeric_limits<double>::infinity();
  double lambda = 0.5, coarse_scale = 4, spatial_sigma = 2, range_sigma = 0;
  int iterations = 10;
  std::vector<bool> selection;  ///< empty: everywhere
};

/// Applies `edit` to `targets` (at their own scale). Throws
/// InvalidInputError for an unknown op or a parameter out of range.
void ApplyEdit(const EditDescription& edit, const Analysis& analysis,
               TargetField& targets);

}  // namespace cdsp::program

#endif  // CDSP_EXAMPLES_EDIT_DESCRIPTION_H_
