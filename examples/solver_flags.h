#ifndef CDSP_EXAMPLES_SOLVER_FLAGS_H_
#define CDSP_EXAMPLES_SOLVER_FLAGS_H_

#include <gflags/gflags_declare.h>

#include "cdsp/solver/reconstruction.h"

// The reconstruction's flags, shared by the programs that solve: the energy
// (--metric, --principal_rule, --curvature_weight, --metric_weight,
// --displacement_weight,
// --angle_barrier_weight, --floor_angle) and the solver (--outer_iterations,
// --lm_iterations, --lm_steps, --initial_trust_radius, --carry_trust_radius,
// --strategy, --min_sigma_gain, --threads, --jacobian, --ordering). Defaults
// are ReconstructionOptions' own. --verbose makes PrintProgress show every
// Levenberg-Marquardt iteration.
DECLARE_string(metric);
DECLARE_string(principal_rule);
DECLARE_string(jacobian);
DECLARE_string(ordering);
DECLARE_string(strategy);

namespace cdsp::program {

/// ReconstructionOptions from the flags. Throws InvalidInputError for a
/// value that names nothing.
ReconstructionOptions SolverOptionsFromFlags();

/// Prints a ProgressEvent on stdout: every outer iteration's σ, and with
/// --verbose every Levenberg-Marquardt iteration's cost and step.
void PrintProgress(const ProgressEvent& event);

}  // namespace cdsp::program

#endif  // CDSP_EXAMPLES_SOLVER_FLAGS_H_
