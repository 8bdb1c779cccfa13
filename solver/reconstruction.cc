#include "solver/reconstruction.h"

#include <ceres/ceres.h>
#include <sys/resource.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

#include "curvature/curvature_field.h"
#include "curvature/discrete_geometry.h"
#include "curvature/mesh_topology.h"
#include "curvature/regions.h"
#include "curvature/score.h"
#include "residuals/conformal_cost_function.h"
#include "residuals/curvature_cost_function.h"
#include "residuals/displacement_cost_function.h"
#include "residuals/isometric_cost_function.h"
#include "residuals/orientation_guard.h"
#include "solver/vertex_ordering.h"

namespace cdsp {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double PeakMemoryMb() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

// The residual blocks of each term, to evaluate their energies apart.
struct Terms {
  std::vector<ceres::ResidualBlockId> curvature, metric, displacement;
};

double Energy(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& blocks) {
  if (blocks.empty()) return 0;
  ceres::Problem::EvaluateOptions options;
  options.residual_blocks = blocks;
  double cost = 0;
  problem.Evaluate(options, &cost, nullptr, nullptr, nullptr);
  return cost;
}

// Reports each Levenberg–Marquardt iteration.
class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const ReconstructionOptions& options, int outer, Clock::time_point start)
      : options_(options), outer_(outer), start_(start) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    ProgressEvent event;
    event.outer_iteration = outer_;
    event.lm_iteration = summary.iteration;
    event.cost = summary.cost;
    event.step_norm = summary.step_norm;
    event.seconds = Seconds(start_);
    options_.progress(event);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const ReconstructionOptions& options_;
  int outer_;
  Clock::time_point start_;
};

// The free vertices each residual block depends on, as compressed rows.
class ResidualVertices {
 public:
  explicit ResidualVertices(const std::vector<bool>& is_free) : is_free_(is_free) {}
  // Returns how many of them are free.
  int Add(const int* first, const int* last) {
    for (const int* v = first; v != last; ++v)
      if (is_free_[*v]) vertices_.push_back(*v);
    offsets_.push_back(static_cast<int>(vertices_.size()));
    return offsets_.back() - offsets_.end()[-2];
  }
  const std::vector<int>& offsets() const { return offsets_; }
  const std::vector<int>& vertices() const { return vertices_; }

 private:
  const std::vector<bool>& is_free_;
  std::vector<int> offsets_{0}, vertices_;
};

// Ends a solve after a number of accepted steps.
class StepLimit : public ceres::IterationCallback {
 public:
  explicit StepLimit(int steps) : steps_(steps) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0 && summary.step_is_successful && ++taken_ >= steps_)
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  int steps_, taken_ = 0;
};

struct ScaleData {
  std::shared_ptr<const RegionSet> regions;
  CurvatureField original;
};

// Faces whose normal turned by more than 90° from `before`, and faces of
// (numerically) zero area in `after`.
void CountBadFaces(const Mesh& before, const Mesh& after, int* flipped, int* degenerate) {
  *flipped = *degenerate = 0;
  for (const auto& f : after.faces) {
    const Eigen::Vector3d n0 =
        (before.vertex(f[1]) - before.vertex(f[0])).cross(before.vertex(f[2]) - before.vertex(f[0]));
    const Eigen::Vector3d a = after.vertex(f[0]), b = after.vertex(f[1]), c = after.vertex(f[2]);
    const Eigen::Vector3d n1 = (b - a).cross(c - a);
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!(n1.norm() > 1e-12 * longest)) ++*degenerate;
    else if (n0.dot(n1) < 0) ++*flipped;
  }
}

}  // namespace

ReconstructionResult Reconstruct(const Mesh& mesh, const MultiScaleTargets& targets,
                                 const std::vector<bool>& fixed,
                                 const ReconstructionOptions& options) {
  const Clock::time_point start = Clock::now();
  const int n = mesh.num_vertices();
  if (static_cast<int>(fixed.size()) != n) {
    throw InvalidInputError("reconstruction: " + std::to_string(fixed.size()) +
                            " fixed flags for " + std::to_string(n) + " vertices");
  }
  if (targets.empty()) throw InvalidInputError("reconstruction: no curvature targets");
  for (const TargetField& t : targets) {
    if (t.size() != n || static_cast<int>(t.mask.size()) != n || static_cast<int>(t.k2.size()) != n)
      throw InvalidInputError("reconstruction: targets for " + std::to_string(t.size()) +
                              " vertices on a mesh of " + std::to_string(n));
    for (int v = 0; v < n; ++v) {
      if ((t.mask[v] & kTargetK1 && !std::isfinite(t.k1[v])) || (t.mask[v] & kTargetK2 && !std::isfinite(t.k2[v])))
        throw InvalidInputError("reconstruction: the target of vertex " + std::to_string(v) + " is not finite");
    }
  }
  if (!(options.curvature_weight >= 0) || !(options.metric_weight >= 0) || !(options.displacement_weight >= 0))
    throw InvalidInputError("reconstruction: weights must not be negative");
  if (options.max_outer_iterations < 1 || options.max_lm_iterations < 1 || options.max_lm_steps < 0)
    throw InvalidInputError("reconstruction: iteration limits must be at least 1 (the step limit at least 0)");

  const auto topology = std::make_shared<const MeshTopology>(BuildTopology(mesh));
  // Regions and original curvatures per target scale: topology, kept fixed.
  std::vector<ScaleData> scales;
  for (const TargetField& t : targets) {
    ScaleData s;
    s.regions = std::make_shared<const RegionSet>(BuildRegions(mesh, *topology, t.radius));
    s.original = ComputeCurvatureField(mesh, *topology, *s.regions);
    scales.push_back(std::move(s));
  }
  const auto cells = std::make_shared<const RegionSet>(BuildRegions(mesh, *topology, 0));
  const std::vector<double> original_areas = ComputeCurvatureField(mesh, *topology, *cells).area;
  std::vector<bool> referenced(n, false);
  for (const auto& f : mesh.faces)
    for (int v : f) referenced[v] = true;
  double total_area = 0;
  int referenced_count = 0;
  for (int v = 0; v < n; ++v) {
    total_area += original_areas[v];
    referenced_count += referenced[v];
  }
  std::vector<bool> is_free(n);
  for (int v = 0; v < n; ++v) is_free[v] = referenced[v] && !fixed[v];
  const double k_c = options.curvature_weight;
  const double k_metric = options.metric_weight / total_area;
  const double k_d = options.displacement_weight / (referenced_count * total_area);

  ReconstructionReport report;
  Mesh current = mesh;
  double best_sigma = 0;
  std::vector<double> best_per_scale(targets.size(), 0);
  std::vector<int> elimination_positions;
  for (int outer = 0; outer < options.max_outer_iterations; ++outer) {
    // The reference of this outer iteration is the current shape.
    const Mesh& reference = current;
    const std::vector<double> reference_areas = ComputeCurvatureField(reference, *topology, *cells).area;
    std::vector<double> x = reference.positions;
    ceres::Problem::Options problem_options;
    ceres::Problem problem(problem_options);
    Terms terms;
    ResidualVertices coupling(is_free);
    long jacobian_nonzeros = 0;
    for (std::size_t s = 0; s < targets.size(); ++s) {
      const TargetField& t = targets[s];
      for (int v = 0; v < n; ++v) {
        if (t.mask[v] == 0 || scales[s].regions->num_dependencies(v) == 0) continue;
        const double w = std::sqrt(k_c * reference_areas[v]);
        ceres::CostFunction* cost =
            options.jacobian == JacobianMode::kAnalytic
                ? new CurvatureCostFunction(topology, scales[s].regions, v, t.k1[v], t.k2[v], t.mask[v], w)
                : NumericCurvatureCostFunction(topology, scales[s].regions, v, t.k1[v], t.k2[v], t.mask[v], w)
                      .release();
        terms.curvature.push_back(problem.AddResidualBlock(
            cost, nullptr, CurvatureParameterBlocks(*scales[s].regions, v, x.data())));
        const int* dependencies = scales[s].regions->dependencies_of(v);
        jacobian_nonzeros += 3L * cost->num_residuals() *
                             coupling.Add(dependencies, dependencies + scales[s].regions->num_dependencies(v));
      }
    }
    if (options.metric == MetricTerm::kConformal) {
      for (const auto& f : reference.faces) {
        std::array<double, 3> angles;
        for (int j = 0; j < 3; ++j)
          angles[j] = CornerAngle(reference.vertex(f[j]), reference.vertex(f[(j + 1) % 3]),
                                  reference.vertex(f[(j + 2) % 3]));
        const double w = std::sqrt(k_metric * TriangleArea(reference.vertex(f[0]), reference.vertex(f[1]),
                                                           reference.vertex(f[2])));
        ceres::CostFunction* cost = options.jacobian == JacobianMode::kAnalytic
                                        ? new ConformalCostFunction(angles, w)
                                        : NumericConformalCostFunction(angles, w).release();
        terms.metric.push_back(
            problem.AddResidualBlock(cost, nullptr, &x[3 * f[0]], &x[3 * f[1]], &x[3 * f[2]]));
        jacobian_nonzeros += 3L * 3 * coupling.Add(f.data(), f.data() + 3);
      }
    } else {
      for (const TopologyEdge& e : topology->edges) {
        // The edge's barycentric area: a third of each adjacent face.
        double area = TriangleArea(reference.vertex(e.from), reference.vertex(e.to), reference.vertex(e.opposite0));
        if (!e.is_boundary())
          area += TriangleArea(reference.vertex(e.to), reference.vertex(e.from), reference.vertex(e.opposite1));
        const double length = (reference.vertex(e.to) - reference.vertex(e.from)).norm();
        const double w = std::sqrt(k_metric * area / 3);
        ceres::CostFunction* cost = options.jacobian == JacobianMode::kAnalytic
                                        ? new IsometricCostFunction(length, w)
                                        : NumericIsometricCostFunction(length, w).release();
        terms.metric.push_back(problem.AddResidualBlock(cost, nullptr, &x[3 * e.from], &x[3 * e.to]));
        const int ends[] = {e.from, e.to};
        jacobian_nonzeros += 3L * coupling.Add(ends, ends + 2);
      }
    }
    // No accepted step may turn a face by 90° or more from the input's
    // orientation (see OrientationGuard), over all outer iterations.
    for (const auto& f : mesh.faces) {
      const Eigen::Vector3d normal =
          (mesh.vertex(f[1]) - mesh.vertex(f[0])).cross(mesh.vertex(f[2]) - mesh.vertex(f[0]));
      problem.AddResidualBlock(new OrientationGuard({normal.x(), normal.y(), normal.z()}), nullptr, &x[3 * f[0]],
                               &x[3 * f[1]], &x[3 * f[2]]);
      jacobian_nonzeros += 3L * coupling.Add(f.data(), f.data() + 3);
    }
    for (int v = 0; v < n; ++v) {
      if (!referenced[v]) continue;
      const std::array<double, 3> at = {reference.positions[3 * v], reference.positions[3 * v + 1],
                                        reference.positions[3 * v + 2]};
      ceres::CostFunction* cost = options.jacobian == JacobianMode::kAnalytic
                                      ? new DisplacementCostFunction(at, std::sqrt(k_d))
                                      : NumericDisplacementCostFunction(at, std::sqrt(k_d)).release();
      terms.displacement.push_back(problem.AddResidualBlock(cost, nullptr, &x[3 * v]));
      if (fixed[v]) problem.SetParameterBlockConstant(&x[3 * v]);
      jacobian_nonzeros += 3L * 3 * coupling.Add(&v, &v + 1);
    }
    SolveInspection inspection;
    inspection.outer_iteration = outer;
    inspection.problem = &problem;
    for (int v = 0; v < n; ++v)
      if (is_free[v]) inspection.free_blocks.push_back(&x[3 * v]);
    if (outer == 0) {
      report.unknowns = 3 * static_cast<int>(inspection.free_blocks.size());
      report.jacobian_nonzeros = jacobian_nonzeros;
    }
    if (outer == 0) {
      report.curvature_energy_before = Energy(problem, terms.curvature);
      report.metric_energy_before = Energy(problem, terms.metric);
      report.displacement_energy_before = Energy(problem, terms.displacement);
    }

    ceres::Solver::Options solver;
    if (options.ordering == FillOrdering::kNestedDissection && !inspection.free_blocks.empty()) {
      // One group per free vertex, numbered in elimination order: Ceres then
      // eliminates in exactly this order (constrained minimum degree with
      // singleton groups). Fixed blocks are constant and drop out.
      // The residuals' structure is the same in every outer iteration.
      if (elimination_positions.empty()) {
        std::vector<int> free_index(n, -1);
        for (int v = 0, k = 0; v < n; ++v)
          if (is_free[v]) free_index[v] = k++;
        std::vector<int> vertices(coupling.vertices().size());
        for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = free_index[coupling.vertices()[i]];
        elimination_positions = NestedDissectionPositions(BuildCouplingGraph(
            static_cast<int>(inspection.free_blocks.size()), coupling.offsets(), vertices));
      }
      inspection.elimination_positions = elimination_positions;
      auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
      for (std::size_t k = 0; k < inspection.free_blocks.size(); ++k)
        ordering->AddElementToGroup(inspection.free_blocks[k], inspection.elimination_positions[k]);
      const int last = static_cast<int>(inspection.free_blocks.size());
      for (int v = 0; v < n; ++v)
        if (referenced[v] && fixed[v]) ordering->AddElementToGroup(&x[3 * v], last);
      solver.linear_solver_ordering = ordering;
    }
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solver.max_num_iterations = options.max_lm_iterations;
    solver.num_threads = options.threads > 0 ? options.threads
                                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    double initial_cost = 0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &initial_cost, nullptr, nullptr, nullptr);
    solver.function_tolerance = options.epsilon;
    solver.gradient_tolerance = options.epsilon * options.epsilon * (1 + initial_cost);
    solver.parameter_tolerance = options.epsilon;
    solver.logging_type = ceres::SILENT;
    ProgressCallback progress(options, outer, start);
    if (options.progress) solver.callbacks.push_back(&progress);
    StepLimit step_limit(options.max_lm_steps);
    if (options.max_lm_steps > 0) solver.callbacks.push_back(&step_limit);
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (!summary.IsSolutionUsable()) {
      throw SolverError("the solver failed in outer iteration " + std::to_string(outer + 1) + ": " +
                        summary.message);
    }
    for (double value : x) {
      if (!std::isfinite(value)) throw SolverError("the solver produced non-finite positions");
    }
    const int lm_iterations = static_cast<int>(summary.iterations.size()) - 1;
    report.lm_iterations += lm_iterations;
    report.lm_iterations_per_outer_iteration.push_back(lm_iterations);
    report.jacobian_evaluations += summary.num_jacobian_evaluations;
    report.residual_evaluations += summary.num_residual_evaluations;
    if (options.inspect_solve) {
      inspection.trust_region_radius = summary.iterations.back().trust_region_radius;
      options.inspect_solve(inspection);
    }
    report.jacobian_seconds += summary.jacobian_evaluation_time_in_seconds;
    report.residual_seconds += summary.residual_evaluation_time_in_seconds;
    report.linear_solver_seconds += summary.linear_solver_time_in_seconds;
    report.minimizer_seconds += summary.minimizer_time_in_seconds;

    Mesh candidate = current;
    candidate.positions = x;
    std::vector<CurvatureField> achieved;
    try {
      for (const ScaleData& s : scales) achieved.push_back(ComputeCurvatureField(candidate, *topology, *s.regions));
    } catch (const DegenerateGeometryError& e) {
      throw SolverError(std::string("the solve made the mesh degenerate: ") + e.what());
    }
    std::vector<CurvatureField> original;
    for (const ScaleData& s : scales) original.push_back(s.original);
    const Score score = ComputeScore(targets, original, achieved, original_areas);
    const double sigma = score.overall.sigma();
    if (outer > 0 && sigma < best_sigma) break;  // never lower σ: keep the previous shape
    const double gain = sigma - best_sigma;
    current = std::move(candidate);
    best_sigma = sigma;
    for (std::size_t s = 0; s < targets.size(); ++s) {
      best_per_scale[s] = score.per_scale[s].defined() ? score.per_scale[s].sigma()
                                                       : std::numeric_limits<double>::quiet_NaN();
    }
    report.sigma_per_outer_iteration.push_back(sigma);
    report.outer_iterations = outer + 1;
    report.curvature_energy_after = Energy(problem, terms.curvature);
    report.metric_energy_after = Energy(problem, terms.metric);
    report.displacement_energy_after = Energy(problem, terms.displacement);
    if (options.progress) {
      ProgressEvent event;
      event.outer = true;
      event.outer_iteration = outer;
      event.cost = summary.final_cost;
      event.sigma = sigma;
      event.seconds = Seconds(start);
      options.progress(event);
    }
    if (outer > 0 && gain < options.min_sigma_gain) break;
  }

  CountBadFaces(mesh, current, &report.flipped_faces, &report.degenerate_faces);
  if (report.flipped_faces > 0 || report.degenerate_faces > 0) {
    throw SolverError("the result has " + std::to_string(report.flipped_faces) + " flipped and " +
                      std::to_string(report.degenerate_faces) + " degenerate faces");
  }
  report.sigma = best_sigma;
  report.sigma_per_scale = best_per_scale;
  double angle_sum = 0;
  int angles = 0;
  for (const auto& f : mesh.faces) {
    for (int j = 0; j < 3; ++j) {
      const int a = f[j], b = f[(j + 1) % 3], c = f[(j + 2) % 3];
      const double change = std::abs(CornerAngle(current.vertex(a), current.vertex(b), current.vertex(c)) -
                                     CornerAngle(mesh.vertex(a), mesh.vertex(b), mesh.vertex(c))) *
                            180 / 3.14159265358979323846;
      angle_sum += change * change;
      report.angle_change_max_degrees = std::max(report.angle_change_max_degrees, change);
      ++angles;
    }
  }
  report.angle_change_rms_degrees = angles > 0 ? std::sqrt(angle_sum / angles) : 0;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  double largest = 0;
  for (int v = 0; v < n; ++v) {
    if (!referenced[v]) continue;
    low = low.cwiseMin(mesh.vertex(v));
    high = high.cwiseMax(mesh.vertex(v));
    largest = std::max(largest, (current.vertex(v) - mesh.vertex(v)).norm());
    report.fixed_vertices += fixed[v];
  }
  report.free_vertices = referenced_count - report.fixed_vertices;
  report.max_displacement_relative = largest / (high - low).norm();
  report.total_seconds = Seconds(start);
  report.peak_memory_mb = PeakMemoryMb();
  return {std::move(current), report};
}

}  // namespace cdsp
