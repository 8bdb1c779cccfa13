#ifndef CDSP_CURVATURE_EDIT_TABLE_H_
#define CDSP_CURVATURE_EDIT_TABLE_H_

// The curvature edits by name: one table of what each edit is called, which
// parameters it takes (with their defaults and the values they accept) and
// how it is applied. The programs' flags and help, the spec files' keys, the
// Python module, the fuzzer and the docs' list all read this table, so an
// edit is added here (and in curvature_edits.h when it needs new math).

#include <map>
#include <string>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_tensor.h"

namespace cdsp {

/// The values an edit parameter accepts.
enum class EditValueKind {
  kNumber,       ///< a finite number
  kBound,        ///< a number, or ±infinity for no bound (not NaN)
  kPositive,     ///< a finite number > 0
  kNonNegative,  ///< a finite number ≥ 0
  kCount,        ///< a whole number ≥ 0
};

/// A parameter of the edits. `name` is the programs' flag and the spec
/// files' key; lengths are in average one-ring radii, as `--scale` is.
struct EditParameter {
  std::string name;
  double default_value;
  EditValueKind kind;
  std::string help;
};

/// What the edits need to know of the mesh.
struct EditContext {
  const Mesh& mesh;
  const MeshTopology& topology;
  double one_ring;  ///< AverageOneRingRadius: the unit of the edits' lengths
  PrincipalRule rule = PrincipalRule::kTangentPlane;  ///< for the fields
                                                      ///< an edit measures
  /// How far the coarse regions and the filters' neighbourhoods reach.
  RegionReach reach = RegionReach::kEuclidean;
};

/// One edit to apply: its name, the curvature it changes, where, and the
/// parameters given (the others take the table's defaults).
struct EditRequest {
  std::string name;
  Which which = Which::kBoth;
  std::map<std::string, double> values;
  std::vector<bool> selection;  ///< one flag per vertex; empty: everywhere

  /// The value given for `parameter`, or its default.
  double value(const std::string& parameter) const;
};

/// An entry of the table.
struct EditDefinition {
  std::string name;
  std::string summary;                  ///< what it does, in one line
  std::vector<std::string> parameters;  ///< names from EditParameters()
  void (*apply)(const EditRequest&, const EditContext&, TargetField&,
                const EditScope&);
};

/// Every parameter, and every edit, in the order the docs list them.
const std::vector<EditParameter>& EditParameters();
const std::vector<EditDefinition>& EditDefinitions();

/// The entry called `name`; throws InvalidInputError listing the names.
const EditDefinition& FindEdit(const std::string& name);
/// The parameter called `name`, or null.
const EditParameter* FindEditParameter(const std::string& name);

/// What a parameter of `kind` accepts, in words ("a positive finite
/// number"): the refusals, the docs and the studio's form say it so.
const char* EditValueKindText(EditValueKind kind);

/// Throws InvalidInputError, with a message that names the edit and the
/// parameter, for an unknown edit, a parameter it does not take, or a value
/// its kind refuses.
void CheckEditRequest(const EditRequest& request);

/// Checks `request`, then applies it to `targets` (at their own scale).
void ApplyEdit(const EditRequest& request, const EditContext& context,
               TargetField& targets);

/// The table as Markdown (edit, parameters with defaults, what it does): the
/// list in docs/curvature.md, which a test compares with this.
std::string EditTableMarkdown();

}  // namespace cdsp

#endif  // CDSP_CURVATURE_EDIT_TABLE_H_
