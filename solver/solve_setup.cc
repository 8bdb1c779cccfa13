#include "cdsp/solver/solve_setup.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>

#include "cdsp/solver/process_memory.h"
#include "cdsp/solver/vertex_ordering.h"

namespace cdsp {
namespace {

// Measured constants of the memory estimate (docs/solver.md): the factor's
// supernodal padding and workspace, and the per-vertex objects (residual
// blocks, cost functions, regions, evaluation buffers).
constexpr double kFactorBytesPerNonzero = 10;
constexpr double kBytesPerFreeVertex = 4096;

}  // namespace

FreeVertices FindFreeVertices(const std::vector<bool>& referenced,
                              const std::vector<bool>& fixed) {
  FreeVertices free;
  const int n = static_cast<int>(referenced.size());
  free.is_free.resize(n);
  free.index.assign(n, -1);
  for (int v = 0; v < n; ++v) {
    free.is_free[v] = referenced[v] && !fixed[v];
    if (free.is_free[v]) free.index[v] = free.count++;
  }
  return free;
}

OuterProblem BuildProblem(const ShapeEnergy& energy, const Mesh& reference,
                          const std::vector<bool>& fixed, double metric_scale,
                          const ReconstructionOptions& options) {
  OuterProblem outer;
  outer.x = reference.positions;
  const int n = reference.num_vertices();
  int anchor = 0;  // the first free vertex
  while (anchor < n && !(energy.referenced()[anchor] && !fixed[anchor]))
    ++anchor;
  auto refusals = std::make_shared<std::atomic<int>>(0);
  ceres::Problem::Options problem_options;
  if (energy.options().fold_guard && anchor < n) {
    outer.guard = energy.MakeFoldGuard(outer.x.data(), refusals);
    problem_options.evaluation_callback = outer.guard.get();
  }
  if (options.single_solve && anchor < n) {
    outer.resets = std::make_unique<ReferenceResets>(
        energy, outer.x.data(), options.max_lm_steps, outer.guard.get());
    problem_options.evaluation_callback = outer.resets.get();
  }
  outer.problem = std::make_unique<ceres::Problem>(problem_options);
  if (outer.guard)
    outer.problem->AddResidualBlock(new FoldVerdict(outer.guard.get()), nullptr,
                                    &outer.x[3 * anchor]);
  outer.terms = energy.AddTo(*outer.problem, outer.x.data(), reference,
                             /*per_face_guards=*/false, metric_scale);
  outer.terms.guard_refusals = refusals;
  if (outer.resets) {
    auto* offset = new ConstantCost;
    outer.problem->AddResidualBlock(offset, nullptr, &outer.x[3 * anchor]);
    outer.resets->Attach(outer.terms, offset);
  }
  for (int v = 0; v < n; ++v)
    if (energy.referenced()[v] && fixed[v])
      outer.problem->SetParameterBlockConstant(&outer.x[3 * v]);
  return outer;
}

namespace {

// The free vertices each residual block depends on, as read from the
// problem (compressed rows of free indices), and the Jacobian's non-zeros.
struct Coupling {
  std::vector<int> offsets{0}, vertices;
  long jacobian_nonzeros = 0;
};

Coupling CouplingOf(const OuterProblem& outer, const FreeVertices& free) {
  Coupling coupling;
  std::vector<ceres::ResidualBlockId> residuals;
  outer.problem->GetResidualBlocks(&residuals);
  std::vector<double*> blocks;
  for (ceres::ResidualBlockId id : residuals) {
    outer.problem->GetParameterBlocksForResidualBlock(id, &blocks);
    int free_blocks = 0;
    for (const double* block : blocks) {
      const int index = free.index[(block - outer.x.data()) / 3];
      if (index < 0) continue;
      coupling.vertices.push_back(index);
      ++free_blocks;
    }
    coupling.offsets.push_back(static_cast<int>(coupling.vertices.size()));
    coupling.jacobian_nonzeros +=
        3L *
        outer.problem->GetCostFunctionForResidualBlock(id)->num_residuals() *
        free_blocks;
  }
  return coupling;
}

// Memory the solver will need, from the matrices it is about to allocate
// (scalar non-zeros: 3 × 3 per block of vertices): the Jacobian and JᵀJ in
// compressed rows (8-byte value, 4-byte column), the supernodal factor
// (values, padded), and what Ceres keeps per parameter and residual.
// Refuses when it exceeds `limit_mb` (0: the memory available now, plus
// what the process already holds).
// With conjugate gradients there is neither JᵀJ nor a factor, only the
// preconditioner's 3 × 3 diagonal blocks (`factor_nonzeros` 0).
void CheckMemory(const CouplingGraph& graph, long jacobian_nonzeros,
                 double factor_nonzeros, double limit_mb,
                 ReconstructionReport& report) {
  const double free = graph.num_vertices();
  const bool factor = factor_nonzeros > 0;
  const double normal_nonzeros =
      factor ? 9 * graph.neighbours.size() / 2.0 + 6 * free : 0;
  const double scalar_factor =
      factor ? 9 * (factor_nonzeros - free) + 6 * free : 9 * free;
  const double bytes = 12.0 * jacobian_nonzeros + 12 * normal_nonzeros +
                       kFactorBytesPerNonzero * scalar_factor +
                       kBytesPerFreeVertex * free;
  const double held_mb = CurrentMemoryMb();
  const double needed_mb = bytes / (1 << 20);
  report.estimated_memory_mb = held_mb + needed_mb;
  report.factor_nonzeros = scalar_factor;
  const double limit = limit_mb > 0 ? limit_mb : AvailableMemoryMb() + held_mb;
  if (limit > 0 && report.estimated_memory_mb > limit) {
    char matrices[120];
    if (factor)
      std::snprintf(matrices, sizeof matrices,
                    "%.3g M Jacobian and %.3g M factor non-zeros",
                    jacobian_nonzeros / 1e6, scalar_factor / 1e6);
    else
      std::snprintf(matrices, sizeof matrices,
                    "%.3g M Jacobian non-zeros, conjugate gradients",
                    jacobian_nonzeros / 1e6);
    char message[400];
    std::snprintf(message, sizeof message,
                  "reconstruction: the solve needs about %.0f MB more (%.0f "
                  "free vertices: %s) on top of the %.0f MB in use, but "
                  "%s %.0f MB; use a coarser mesh, fix "
                  "more vertices, or raise the limit",
                  needed_mb, free, matrices, held_mb,
                  limit_mb > 0 ? "the limit is" : "the machine has", limit);
    throw InsufficientMemoryError(message);
  }
}

}  // namespace

std::vector<int> PlanFactorization(const OuterProblem& outer,
                                   const FreeVertices& free,
                                   const ReconstructionOptions& options,
                                   ReconstructionReport& report) {
  const Coupling coupling = CouplingOf(outer, free);
  report.unknowns = 3 * free.count;
  report.jacobian_nonzeros = coupling.jacobian_nonzeros;
  const CouplingGraph graph =
      BuildCouplingGraph(free.count, coupling.offsets, coupling.vertices);
  if (options.linear_solver != LinearSolver::kConjugateGradients) {
    double factor_nonzeros = 0;
    std::vector<int> positions =
        NestedDissectionPositions(graph, &factor_nonzeros);
    report.linear_solver = LinearSolver::kSparseCholesky;
    if (options.linear_solver == LinearSolver::kSparseCholesky) {
      CheckMemory(graph, coupling.jacobian_nonzeros, factor_nonzeros,
                  options.memory_limit_mb, report);
      return positions;
    }
    try {
      CheckMemory(graph, coupling.jacobian_nonzeros, factor_nonzeros,
                  AutoCholeskyLimitMb(options.memory_limit_mb,
                                      AvailableMemoryMb(), CurrentMemoryMb()),
                  report);
      return positions;
    } catch (const InsufficientMemoryError&) {
      // kAuto: the factor does not fit; conjugate gradients need J alone.
    }
  }
  report.linear_solver = LinearSolver::kConjugateGradients;
  CheckMemory(graph, coupling.jacobian_nonzeros, 0, options.memory_limit_mb,
              report);
  return {};
}

std::shared_ptr<ceres::ParameterBlockOrdering> EliminationOrdering(
    OuterProblem& outer, const FreeVertices& free,
    const std::vector<int>& positions) {
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (int v = 0; v < static_cast<int>(free.index.size()); ++v) {
    if (free.index[v] >= 0)
      ordering->AddElementToGroup(&outer.x[3 * v], positions[free.index[v]]);
    else if (outer.problem->HasParameterBlock(&outer.x[3 * v]))
      ordering->AddElementToGroup(&outer.x[3 * v], free.count);
  }
  return ordering;
}

ceres::Solver::Options SolverOptions(const ReconstructionOptions& options,
                                     LinearSolver linear_solver,
                                     double radius) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  if (linear_solver == LinearSolver::kConjugateGradients) {
    // Inexact steps: CG on the normal equations, ended at Ceres' forcing
    // sequence (eta), preconditioned by JᵀJ's 3 × 3 diagonal blocks.
    solver.linear_solver_type = ceres::CGNR;
    solver.preconditioner_type = ceres::JACOBI;
    solver.max_linear_solver_iterations = options.max_cg_iterations;
  }
  solver.trust_region_strategy_type = options.strategy == StepStrategy::kDogleg
                                          ? ceres::DOGLEG
                                          : ceres::LEVENBERG_MARQUARDT;
  solver.max_num_iterations = options.max_lm_iterations;
  solver.initial_trust_region_radius = radius;
  solver.max_trust_region_radius = options.max_trust_radius;
  solver.num_threads =
      options.threads > 0
          ? options.threads
          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  solver.function_tolerance = options.epsilon;
  solver.gradient_tolerance =
      0;  // SolveMonitor tests it, relative to the initial cost
  solver.parameter_tolerance = options.epsilon;
  solver.logging_type = ceres::SILENT;
  if (options.single_solve) {
    // One solve holds every outer iteration; the constant cost grows with
    // the resets, so Ceres' relative cost test would end it early: the
    // outer iterations' σ test ends it instead.
    solver.max_num_iterations =
        options.max_lm_iterations * options.max_outer_iterations;
    solver.function_tolerance = 0;
  }
  return solver;
}

}  // namespace cdsp
