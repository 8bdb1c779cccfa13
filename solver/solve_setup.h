#ifndef CDSP_SOLVER_SOLVE_SETUP_H_
#define CDSP_SOLVER_SOLVE_SETUP_H_

// A solve's set-up (internal to the solver): which vertices are free, one
// outer iteration's Ceres problem, the memory admission and the
// factorization's plan, and Ceres' options.

#include <ceres/ceres.h>

#include <memory>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/residuals/fold_guard.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/reference_resets.h"
#include "cdsp/solver/shape_energy.h"

namespace cdsp {

/// The vertices, free or not, in the order of the free vertices' indices:
/// index[v] is vertex v's place among the free ones, −1 for the others.
struct FreeVertices {
  std::vector<bool> is_free;
  std::vector<int> index;
  int count = 0;
};

/// The free vertices: referenced by a face and not fixed.
FreeVertices FindFreeVertices(const std::vector<bool>& referenced,
                              const std::vector<bool>& fixed);

/// One outer iteration's problem (or, with single_solve, a whole
/// evolution's) over its own copy of the positions.
struct OuterProblem {
  std::vector<double> x;
  std::unique_ptr<MeshFoldGuard> guard;
  std::unique_ptr<ReferenceResets> resets;  // with single_solve
  std::unique_ptr<ceres::Problem> problem;  // destroyed before the above
  EnergyBlocks terms;
};

/// The fold guard as one evaluation callback and one verdict row, not a
/// residual per face: a sixth of the Jacobian's non-zeros fewer. The verdict
/// comes first, so a folded trial point costs no other evaluation. With
/// single_solve, the reference resets are the problem's callback, and the
/// constant cost sits on the same free vertex.
OuterProblem BuildProblem(const ShapeEnergy& energy, const Mesh& reference,
                          const std::vector<bool>& fixed, double metric_scale,
                          const ReconstructionOptions& options);

/// The elimination position of each free vertex (nested dissection of the
/// coupling graph), after the memory check its factor's size allows; none
/// with conjugate gradients, which LinearSolver::kAuto chooses (in
/// report.linear_solver) where the factor does not fit. The
/// residuals' structure is the same in every outer iteration but for the
/// hinge barriers, whose vertices the curvature terms mostly couple already.
std::vector<int> PlanFactorization(const OuterProblem& outer,
                                   const FreeVertices& free,
                                   const ReconstructionOptions& options,
                                   ReconstructionReport& report);

/// One ordering group per free vertex, numbered in elimination order: Ceres
/// then eliminates in exactly this order (constrained minimum degree with
/// singleton groups). Fixed blocks are constant and drop out.
std::shared_ptr<ceres::ParameterBlockOrdering> EliminationOrdering(
    OuterProblem& outer, const FreeVertices& free,
    const std::vector<int>& positions);

/// Ceres' options for one solve: the strategy, the linear solver, and the
/// convergence test of Eq. 14 (see ReconstructionOptions::max_lm_iterations).
ceres::Solver::Options SolverOptions(const ReconstructionOptions& options,
                                     LinearSolver linear_solver, double radius);

}  // namespace cdsp

#endif  // CDSP_SOLVER_SOLVE_SETUP_H_
