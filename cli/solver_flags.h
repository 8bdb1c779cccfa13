#ifndef CDSP_CLI_SOLVER_FLAGS_H_
#define CDSP_CLI_SOLVER_FLAGS_H_

#include "cdsp/solver/reconstruction.h"

// The reconstruction's flags, shared by the programs that solve: one per
// option of the option table (solver/option_table.h), under the option's
// name (and its earlier names), with its default, help and checks. --verbose
// makes PrintProgress show every Levenberg-Marquardt iteration.

namespace cdsp::program {

/// ReconstructionOptions from the flags. Throws InvalidInputError naming
/// the flag for a value the option does not accept.
ReconstructionOptions SolverOptionsFromFlags();

/// Prints a ProgressEvent on stdout: every outer iteration's σ, and with
/// --verbose every Levenberg-Marquardt iteration's cost and step.
void PrintProgress(const ProgressEvent& event);

}  // namespace cdsp::program

#endif  // CDSP_CLI_SOLVER_FLAGS_H_
