#ifndef CDSP_SOLVER_EDIT_SPEC_H_
#define CDSP_SOLVER_EDIT_SPEC_H_

// Edit specs: targets at several scales, each from edits of the edit table
// in several regions, written as JSON (docs/solver.md, "--spec FILE.json"):
//
//   {"scales": [{"scale": 0, "edits": [{"op": "scale", "factor": 0.5,
//                                       "region": {"center": [0, 0, 0],
//                                                  "radius": 0.2}}]},
//               {"scale": 4, "region": {"vertices": [1, 2, 3]},
//                "edits": [{"op": "set", "which": "k2", "value": 0}]}]}
//
// A scale's targets start from the mesh's curvatures at that scale (in
// its region only, when it has one); its edits apply in order, each in its
// own region or everywhere. cdsp_edit --spec and Python's
// cdsp.targets_from_spec read specs here.

#include <string>
#include <string_view>

#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/edit_table.h"

namespace cdsp {

/// The targets `text` describes on `context`'s mesh (its one-ring radius
/// is the unit of scales; its rule and reach build every scale's field).
/// Throws InvalidInputError naming `source` (a file's path), the entry
/// (scales[1].edits[0]) and the problem: malformed JSON, an unknown key, a
/// negative scale, a region that holds no vertex, an edit the table
/// refuses.
MultiScaleTargets TargetsFromSpec(std::string_view text,
                                  const EditContext& context,
                                  const std::string& source);

}  // namespace cdsp

#endif  // CDSP_SOLVER_EDIT_SPEC_H_
