#ifndef CDSP_SOLVER_RECONSTRUCTION_H_
#define CDSP_SOLVER_RECONSTRUCTION_H_

#include <functional>
#include <string>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/solver/shape_energy.h"

namespace ceres {
class Problem;
}  // namespace ceres

namespace cdsp {

/// The elimination order of the sparse Cholesky factorization, the
/// reconstruction's largest cost.
enum class FillOrdering {
  /// Nested dissection (METIS) of the vertices' coupling graph, postordered
  /// (see vertex_ordering.h), handed to Ceres as one ordering group per
  /// vertex.
  kNestedDissection,
  /// Ceres' own choice (approximate minimum degree on the parameter blocks).
  kSolverDefault,
};

/// How each solve chooses its steps: both are Ceres trust-region methods
/// over the same sparse normal Cholesky factorization.
enum class StepStrategy {
  /// Levenberg–Marquardt (the paper's): every trial step, accepted or not,
  /// factorizes JᵀJ + D once.
  kLevenbergMarquardt,
  /// Powell's dogleg: a rejected step re-uses the last factorization.
  kDogleg,
};

/// What the targets of fixed vertices are. A fixed vertex whose curvature
/// region holds no free vertex cannot change its curvature; one at the edge
/// of the fixed set can, only through its free neighbours.
enum class FixedTargets {
  /// Every fixed vertex keeps its own (the mesh's) curvatures as targets, at
  /// every scale: the edit asks nothing of what is held (the paper's
  /// experiments), and σ measures the edit where the shape can move.
  kOriginal,
  /// The targets as given: an edit of a fixed vertex counts in σ, which
  /// then has a bound below 1 where no free vertex can meet it
  /// (ReconstructionReport::sigma_bound).
  kEdited,
};

/// How each Levenberg–Marquardt step's linear system is solved.
enum class LinearSolver {
  /// Sparse Cholesky of JᵀJ + D (CHOLMOD, supernodal): exact steps, the
  /// factor's memory (the largest part of a large solve's).
  kSparseCholesky,
  /// Conjugate gradients on the normal equations (Ceres' CGNR) with the
  /// block-Jacobi preconditioner: inexact steps, the memory of J alone.
  kConjugateGradients,
  /// Sparse Cholesky where its memory estimate fits memory_limit_mb (or
  /// without a limit half of the memory the machine has), else conjugate
  /// gradients: chosen per solve, so per level.
  kAuto,
};

template <>
struct EnumNames<LinearSolver> {
  static constexpr std::pair<LinearSolver, const char*> kTable[] = {
      {LinearSolver::kSparseCholesky, "sparse_cholesky"},
      {LinearSolver::kConjugateGradients, "cgnr"},
      {LinearSolver::kAuto, "auto"}};
};
template <>
struct EnumNames<FixedTargets> {
  static constexpr std::pair<FixedTargets, const char*> kTable[] = {
      {FixedTargets::kOriginal, "original"}, {FixedTargets::kEdited, "edited"}};
};
template <>
struct EnumNames<FillOrdering> {
  static constexpr std::pair<FillOrdering, const char*> kTable[] = {
      {FillOrdering::kNestedDissection, "nested_dissection"},
      {FillOrdering::kSolverDefault, "solver_default"}};
};
template <>
struct EnumNames<StepStrategy> {
  static constexpr std::pair<StepStrategy, const char*> kTable[] = {
      {StepStrategy::kLevenbergMarquardt, "levenberg_marquardt"},
      {StepStrategy::kDogleg, "dogleg"}};
};

/// What `ReconstructionOptions::inspect_solve` sees after each solve.
struct SolveInspection {
  int outer_iteration = 0;
  ceres::Problem* problem = nullptr;  ///< at the solve's final positions
  /// The parameter blocks of the free vertices, in vertex order.
  std::vector<double*> free_blocks;
  /// With kNestedDissection: the elimination position of each free block.
  std::vector<int> elimination_positions;
  /// Levenberg–Marquardt's final trust-region radius (the damping is its
  /// inverse).
  double trust_region_radius = 0;
};

/// One line of progress: after every Levenberg–Marquardt iteration and
/// after every outer (metric evolution) iteration.
struct ProgressEvent {
  bool outer = false;  ///< true: an outer iteration finished
  int outer_iteration = 0;
  int lm_iteration = 0;
  double cost = 0;
  double step_norm = 0;
  double sigma = 0;    ///< overall σ after the outer iteration (outer events)
  double seconds = 0;  ///< since the start of the reconstruction
  /// The level being solved (ReconstructionOptions::levels), counted from
  /// the coarsest (0) to the input (levels − 1), and its vertices.
  int level = 0;
  int levels = 1;
  int level_vertices = 0;
  /// Outer events: an estimate of the seconds the reconstruction has left,
  /// from the pace and the shrinking gains of the outer iterations so far
  /// (and, on several levels, the finer levels' sizes); −1 where it
  /// cannot be made (each level's first outer iteration, or one that
  /// gained nothing). A guess, not a bound: the stopping rule decides.
  double seconds_left = -1;
};

/// How the reconstruction runs: the energy's terms and weights
/// (ShapeEnergyOptions, shape_energy.h), and how it is minimized.
struct ReconstructionOptions : ShapeEnergyOptions {
  /// The targets of the fixed vertices (FixedTargets; every program and
  /// the Python module use this one default).
  FixedTargets fixed_targets = FixedTargets::kOriginal;
  /// Metric evolution (§4): after each outer iteration (a solve, or with
  /// single_solve its share of one) the reference angles, lengths,
  /// positions and areas are reset to the new shape, up to this many outer
  /// iterations, stopping early after two in a row in which σ gains less
  /// than `min_sigma_gain`. An outer iteration that lowers σ counts as one
  /// that gained nothing, and the result is the best shape of all.
  int max_outer_iterations = 60;
  double min_sigma_gain = 1e-3;
  /// Continuation of the metric weight: when an outer iteration gains less
  /// than 10 × min_sigma_gain, the following solves' metric weight is a
  /// third of the last one's, down to metric_weight × this floor, and the
  /// loop ends only at a gain under min_sigma_gain once the floor is
  /// reached. The reference moves on with the shape in every outer
  /// iteration, so a lighter metric term lets each solve move further while
  /// the angle barrier and the fold guard keep the triangles in shape; where
  /// the evolution crawls (Table 1's blob, docs/solver.md) it is what keeps
  /// it evolving. 1 (the default): no continuation.
  double metric_continuation_floor = 1;
  /// Stiffening of the metric weight on refusals: after an outer iteration
  /// in which the fold guard or a wall (sliver, collapse) refused a step,
  /// the metric weight is tripled, up to metric_weight × this; after one
  /// without, it falls by √2, down to metric_weight (the continuation's).
  /// A problem whose first step is refused starts again, stiffer, instead
  /// of letting the refusals shrink its fresh trust radius (five in a row
  /// on a 133k-vertex mesh). The metric term resets with every reference, so
  /// a stiffer one only shortens the steps, and where the targets ask for
  /// changes at the triangles' own scale (sharp creases on a fine mesh) it
  /// keeps them from sliding the small triangles over each other. 1: off.
  double max_metric_stiffening = 30;
  /// The shape bound (0: none): an outer iteration after which the shape's
  /// largest stretch contrast or displacement roughness against the input
  /// (core/shape_sanity.h) exceeds this is undone and ends the loop, as one
  /// that lowers σ does: the result never holds a spike or a flung vertex
  /// past the bound, whatever σ the next outer iteration would have had
  /// (docs/solver.md, "Spikes").
  double shape_bound = kSpikeLevel;

  /// The coarse-to-fine solve (docs/solver.md, "Levels"): the mesh is
  /// decimated to `levels` − 1 coarser meshes, down to `coarsest_vertices`
  /// (each at most kLevelRatio, 8, times smaller than the next finer one);
  /// the coarsest is solved first, for targets that ask of each coarse
  /// vertex the change the input's targets ask of the vertices it stands
  /// for, and each level's solution, carried to the next finer mesh, is
  /// where that level's solve starts. Every level runs the metric
  /// evolution with these options; the finest, the input, then needs few
  /// iterations. 1: the input alone. 0 (the default): as many levels as
  /// the mesh's size asks: one up to `single_level_vertices`, above that
  /// one more for every kLevelRatio times `coarsest_vertices`.
  /// The coarsest level runs the metric evolution to its end as a solve on
  /// one level does; each finer level ends at its first outer iteration
  /// that gains less σ than `level_sigma_gain` (without the metric
  /// continuation): its outer iterations cost more than the coarsest
  /// level's whole solve, and it starts where the coarser evolution ended.
  int levels = 0;
  int single_level_vertices = 50000;
  int coarsest_vertices = 8000;
  double level_sigma_gain = 0.01;

  /// Levenberg–Marquardt per outer iteration, at most `max_lm_iterations`
  /// (rejected trial steps included), with the convergence test of Eq. 14
  /// mapped onto Ceres: function_tolerance = ε (Ceres' relative change of
  /// the cost, Eq. 14's first test), parameter_tolerance = ε (relative
  /// step), and gradient_tolerance = ε² (1 + F0), F0 the initial cost.
  /// Eq. 14's gradient bound ε^(1/3) (1 + F) is too loose for Ceres'
  /// absolute gradient test with residuals weighted by sqrt(area): it ends
  /// each solve after one step (measured: a unit sphere with κ → 0.5
  /// reached radius 1.77, σ 0.983, in 3 LM iterations; with ε², radius
  /// 1.995, σ 0.9998, in 10).
  int max_lm_iterations = 50;
  /// When positive, each outer iteration also ends after this many
  /// accepted steps and the metric evolution carries on from there; 0: each
  /// solve runs to convergence (not with single_solve). A solve's first
  /// accepted steps bring most of its σ, and the reference then moves on
  /// with the shape: with the angle barrier holding the triangles, short
  /// outer iterations reach a σ as high as or higher than converged solves
  /// on the README's bunny and on Table 1, with a fifth to a half of the
  /// factorizations (docs/solver.md, "Levers"). One step, in one solve, is
  /// the default.
  int max_lm_steps = 1;
  /// The trust region's radius at the start of each solve (Ceres'
  /// initial_trust_region_radius; the radius bounds the step in Ceres'
  /// Jacobi-scaled coordinates, and LM grows it at most 3× per accepted
  /// step). The default, Ceres' own, makes the first step nearly a
  /// Gauss–Newton step: fast where the targets ask for a large move (a
  /// rescaling), but on noisy inputs that step can throw a shape out of
  /// form while lowering the energy; 10 keeps it (docs/solver.md, "The
  /// first step", has the measurements of both).
  double initial_trust_radius = 1e4;
  /// Each solve after the first starts at the trust radius the previous
  /// one ended with (at most initial_trust_radius) instead of starting
  /// over: the metric evolution's solves are alike, and a radius that had
  /// to shrink need not be found again by rejected steps.
  bool carry_trust_radius = true;
  /// The largest the trust radius may grow (Ceres' max_trust_region_radius;
  /// the default is Ceres' own). In one solve (single_solve) the radius
  /// carries over the whole evolution and, on a large move, grows far past
  /// the first: a sphere asked for κ × 0.8 gains σ 0.137 in its first step
  /// at 1e4 and 0.64 at 1e5. On a noisy input set it to the initial radius
  /// (cdsp_reproduce's Figure 8 does), as the first step's caution should
  /// then hold for every step.
  double max_trust_radius = 1e16;
  /// Runs the whole metric evolution as one Ceres solve: after every
  /// `max_lm_steps` accepted steps (which must then be positive) the
  /// problem's evaluation callback scores the shape, and if the evolution
  /// goes on, moves the energy's reference to it (ShapeEnergy::
  /// SetReference) before Ceres evaluates its Jacobian there; a constant
  /// residual keeps the energy continuous across the move, so that Ceres'
  /// step test and trust radius carry on. Same outer iterations, same
  /// stopping rules, without building, preprocessing and analysing a new
  /// problem each time (docs/solver.md, "One solve"). A move that would
  /// need other hinge barriers starts a new solve.
  bool single_solve = true;
  StepStrategy strategy = StepStrategy::kLevenbergMarquardt;
  double epsilon = 1e-6;
  int threads = 0;  ///< 0: all cores
  /// The memory the solve may use, in MB; 0: what the machine has available
  /// when it starts (MemAvailable, or a cgroup's limit). Before the solver
  /// allocates its matrices, their size is estimated from the Jacobian's
  /// non-zeros and the factor's symbolic analysis (report
  /// estimated_memory_mb), and a solve that would not fit is refused with
  /// InsufficientMemoryError instead of being killed.
  double memory_limit_mb = 0;
  FillOrdering ordering = FillOrdering::kNestedDissection;
  /// The steps' linear solver (LinearSolver), and with conjugate gradients
  /// the most iterations per step.
  LinearSolver linear_solver = LinearSolver::kAuto;
  int max_cg_iterations = 500;

  /// Called for every ProgressEvent when set (the library prints nothing).
  std::function<void(const ProgressEvent&)> progress;
  /// Called after each outer iteration's solve when set, before the problem
  /// is destroyed (benchmarks read its Jacobian).
  std::function<void(const SolveInspection&)> inspect_solve;
  /// Polled after every Levenberg–Marquardt iteration and before each
  /// solve when set: once it returns true the reconstruction stops at the
  /// last accepted iterate and returns the best shape so far with
  /// `report.interrupted` set (a program's Ctrl-C handling sets it).
  std::function<bool()> interrupted;
};

/// Why the metric evolution ended (ReconstructionReport::stop_reason).
enum class StopReason {
  /// Two outer iterations in a row gained less than min_sigma_gain (an
  /// outer iteration that lowers σ counts as one that gained nothing).
  kSlowGains,
  /// A finer level's outer iteration gained less than level_sigma_gain.
  kLevelGain,
  /// The next outer iteration passed shape_bound and was undone.
  kShapeBound,
  /// max_outer_iterations.
  kOuterIterationLimit,
  /// Eq. 14's gradient test.
  kConverged,
  /// Ceres ended the solve by its own tests: the steps vanished (refused
  /// steps shrink the trust radius until they do), its iteration limit.
  kSolverEnded,
  /// ReconstructionOptions::interrupted.
  kInterrupted,
};

template <>
struct EnumNames<StopReason> {
  static constexpr std::pair<StopReason, const char*> kTable[] = {
      {StopReason::kSlowGains, "slow_gains"},
      {StopReason::kLevelGain, "level_gain"},
      {StopReason::kShapeBound, "shape_bound"},
      {StopReason::kOuterIterationLimit, "outer_iteration_limit"},
      {StopReason::kConverged, "converged"},
      {StopReason::kSolverEnded, "solver_ended"},
      {StopReason::kInterrupted, "interrupted"}};
};

/// One level of a solve on several levels (ReconstructionOptions::levels).
struct LevelReport {
  int vertices = 0;
  int outer_iterations = 0;
  int lm_iterations = 0;
  int factorizations = 0;
  /// σ of the shape the level started at (the coarser level's solution
  /// carried to it; 0 for the coarsest) and of its result, both against
  /// the level's own targets. A carried shape with σ < 0 meets them worse
  /// than the level's own shape: the level starts from its own instead
  /// (`start_kept` false).
  double start_sigma = 0;
  bool start_kept = false;
  /// Carried vertices moved back toward the level's own shape so that no
  /// face starts past the sliver wall or folded.
  int pulled_back = 0;
  /// Rounds of smoothing the carried displacement got beyond the carry's
  /// own, chosen by the start's σ (SmoothCarriedShape, multilevel.h).
  int carry_smoothing = 0;
  double sigma = 0;
  StopReason stop_reason = StopReason::kOuterIterationLimit;
  double seconds = 0;  ///< the level's solve, with its set-up
  double estimated_memory_mb = 0;
  LinearSolver linear_solver = LinearSolver::kSparseCholesky;  ///< used
};

/// ReconstructionReport::stalled_by_triangles: a solve that ended below
/// this share of σ's bound.
inline constexpr double kStalledShare = 0.9;

/// The work of a solve, all of whose counts add up over solves and levels.
struct SolveWork {
  int lm_iterations = 0;  ///< successful and unsuccessful steps, all solves
  /// The unsuccessful ones, and why: the fold guard refused the step (a
  /// face would have folded over its neighbours), a term's evaluation
  /// failed (a corner past the angle barrier's wall, a collapsed face or
  /// region), or the cost did not decrease enough (the trust-region test).
  int rejected_lm_steps = 0;
  int rejected_by_guard = 0;
  int rejected_non_finite = 0;
  int rejected_cost_increase = 0;
  /// Sparse Cholesky factorizations, the reconstruction's unit of cost: one
  /// per Levenberg–Marquardt iteration (rejected ones included); with
  /// StepStrategy::kDogleg, one per new Jacobian.
  int factorizations = 0;
  int jacobian_evaluations = 0;
  int residual_evaluations = 0;
  double jacobian_seconds = 0;
  double residual_seconds = 0;
  double linear_solver_seconds = 0;
  double minimizer_seconds = 0;  ///< inside Levenberg–Marquardt, all solves

  SolveWork& operator+=(const SolveWork& other);
};

/// What happened, for the report: the work (SolveWork, summed over the
/// levels) and everything else.
struct ReconstructionReport : SolveWork {
  /// In the order of the targets; NaN where σ is undefined (the scale's
  /// targets equal the original curvatures, as for "keep the fine scale").
  std::vector<double> sigma_per_scale;
  double sigma = 0;          ///< overall (Eq. 16)
  double initial_sigma = 0;  ///< before any solve: 0
  std::vector<double> sigma_per_outer_iteration;
  int outer_iterations = 0;
  /// The metric weight of the last solve over metric_weight: below 1 after
  /// continuation (metric_continuation_floor).
  double metric_scale = 1;
  /// The stiffening of the metric weight the last solve had
  /// (max_metric_stiffening), and the largest any had.
  double metric_stiffening = 1;
  double max_metric_stiffening_reached = 1;
  std::vector<int> lm_iterations_per_outer_iteration;
  int unknowns = 0;            ///< 3 × free vertices
  long jacobian_nonzeros = 0;  ///< of the first solve's Jacobian
  /// Energy per term of EnergyBlocks::Terms (½ k Σ, as Ceres' cost), by
  /// name, before the first and after the last solve.
  std::vector<std::pair<std::string, double>> energy_before, energy_after;
  /// Inner angles, original against result, in degrees.
  double angle_change_rms_degrees = 0;
  double angle_change_max_degrees = 0;
  /// The result's smallest inner angle, in degrees, and the faces with a
  /// corner below 5° (or below half the input's smallest angle, when the input
  /// is already thinner there): slivers the angle barrier did not prevent.
  /// Reported, not refused.
  double smallest_angle_degrees = 0;
  int sliver_faces = 0;
  /// The highest σ any solve can reach with these fixed vertices
  /// (ShapeEnergy::BestScore): below 1 when targets lie where every vertex
  /// that moves the curvature is fixed; `unreachable_targets` counts them.
  double sigma_bound = 1;
  int unreachable_targets = 0;
  /// Largest vertex displacement divided by the bounding-box diagonal.
  double max_displacement_relative = 0;
  /// The same after the similarity that best maps the input onto the
  /// result, at the input's size, and that similarity's scale
  /// (MeasureShapeChange): a result that is its input rescaled has a large
  /// displacement but no shape change.
  double max_shape_change_relative = 0;
  double similarity_scale = 1;
  /// Shape sanity of the result against the input (core/shape_sanity.h):
  /// both measures stay near 1 for smooth deformations and rise where a
  /// vertex is flung out or a spike grows, which σ does not see. The
  /// largest stretch contrast and the edges above kStretchContrastLimit
  /// (3), the largest displacement roughness and the vertices above
  /// kRoughnessLimit (5), the vertex where each is largest (−1: none), and
  /// every flagged vertex (ascending).
  double max_stretch_contrast = 1;
  int stretched_edges = 0;
  int worst_stretch_vertex = -1;
  double max_displacement_roughness = 0;
  int rough_vertices = 0;
  int worst_roughness_vertex = -1;
  /// New creases (edges whose bend grew past kCreaseGrowthDegrees to more
  /// than kCreaseDegrees), their share of the judged edges, the largest
  /// growth of a bend in degrees and an endpoint of its edge (−1: none).
  int new_creases = 0;
  double new_crease_share = 0;
  double max_bend_growth_degrees = 0;
  int worst_bend_vertex = -1;
  std::vector<int> flagged_vertices;
  /// Faces folded over: whose normal is further from more than half of its
  /// edge neighbours' than the fold guard allows (ShapeEnergyOptions::
  /// fold_angle_degrees, FoldLimit); and faces of (numerically) zero area.
  /// Either makes the result unusable (SolverError). A face may turn far from
  /// its input orientation without folding: a large smooth deformation does.
  int flipped_faces = 0;
  int degenerate_faces = 0;
  double total_seconds = 0;
  double peak_memory_mb = 0;
  /// The peak memory the solve was admitted with (see memory_limit_mb):
  /// what the process held before the solver's matrices, plus their
  /// estimate; and the scalar non-zeros of the factor it counts.
  double estimated_memory_mb = 0;
  double factor_nonzeros = 0;
  /// The linear solver the steps used: linear_solver, or under kAuto the
  /// one it chose.
  LinearSolver linear_solver = LinearSolver::kSparseCholesky;
  int fixed_vertices = 0;
  int free_vertices = 0;
  /// `options.interrupted` stopped the reconstruction early: the result is
  /// the best shape reached until then, not a converged one.
  bool interrupted = false;
  /// The loop ended because the next outer iteration broke
  /// ReconstructionOptions::shape_bound (and was undone).
  bool stopped_at_shape_bound = false;
  /// Why the (finest level's) evolution ended.
  StopReason stop_reason = StopReason::kOuterIterationLimit;
  /// Empty, or why the result is far from what the solve promised: σ
  /// below half of its bound, or a level more than 0.05 below the coarser
  /// level's σ. It names the rejected steps by reason and the stopping
  /// rule; programs print it as a warning (cdsp_edit's --strict fails).
  std::string shortfall;
  /// σ ended below kStalledShare of its bound, and the fold guard or a
  /// wall refused at least a quarter of the steps: the triangles, not the
  /// targets, held the solve. On a mesh with slivers a remeshed copy then
  /// reaches its targets (docs/solver.md, "Poor meshes"; cdsp_edit --remesh).
  bool stalled_by_triangles = false;
  /// With several levels, each one, coarsest first (empty for one). The
  /// report's counts of work and its times (LM iterations, rejected steps,
  /// factorizations, evaluations, seconds) are summed over the levels;
  /// everything else describes the finest level's solve and its result.
  std::vector<LevelReport> levels;
};

struct ReconstructionResult {
  Mesh mesh;  ///< same vertices and faces as the input, new positions
  ReconstructionReport report;
  /// The targets the solve met and σ scores: the given ones, with the
  /// fixed vertices' as `fixed_targets` says (FixedTargetsOf).
  MultiScaleTargets targets;
};

/// `targets` with the fixed vertices' targets as `options.fixed_targets`
/// says: with kOriginal, each fixed vertex's κ1 and κ2 at each target's
/// scale are the mesh's own (measured by options' principal rule and
/// region reach); with kEdited, `targets` unchanged.
MultiScaleTargets FixedTargetsOf(const Mesh& mesh,
                                 const MultiScaleTargets& targets,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options);

/// Rebuilds the surface whose curvatures best match `targets` (paper §4):
/// Levenberg–Marquardt with sparse normal Cholesky (CHOLMOD) on one
/// parameter block per vertex, the curvature terms of every scale with
/// targets, the metric and displacement terms, `fixed` vertices held
/// constant (their positions are bit-identical in the result), inside the
/// metric-evolution loop. Unreferenced vertices stay where they are.
///
/// Throws InvalidInputError for an invalid mesh or targets that do not fit
/// it, and SolverError when no usable shape results.
ReconstructionResult Reconstruct(const Mesh& mesh,
                                 const MultiScaleTargets& targets,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options = {});

}  // namespace cdsp

#endif  // CDSP_SOLVER_RECONSTRUCTION_H_
