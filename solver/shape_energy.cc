#include "cdsp/solver/shape_energy.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/residuals/angle_barrier_cost_function.h"
#include "cdsp/residuals/conformal_cost_function.h"
#include "cdsp/residuals/curvature_cost_function.h"
#include "cdsp/residuals/displacement_cost_function.h"
#include "cdsp/residuals/fold_guard.h"
#include "cdsp/residuals/hinge_barrier_cost_function.h"
#include "cdsp/residuals/isometric_cost_function.h"

namespace cdsp {
namespace {

void CheckTargets(const Mesh& mesh, const MultiScaleTargets& targets) {
  const int n = mesh.num_vertices();
  if (targets.empty())
    throw InvalidInputError("shape energy: no curvature targets");
  for (const TargetField& t : targets) {
    if (t.size() != n || static_cast<int>(t.mask.size()) != n ||
        static_cast<int>(t.k2.size()) != n)
      throw InvalidInputError("shape energy: targets for " +
                              std::to_string(t.size()) +
                              " vertices on a mesh of " + std::to_string(n));
    for (int v = 0; v < n; ++v) {
      if ((t.mask[v] & kTargetK1 && !std::isfinite(t.k1[v])) ||
          (t.mask[v] & kTargetK2 && !std::isfinite(t.k2[v])))
        throw InvalidInputError("shape energy: the target of vertex " +
                                std::to_string(v) + " is not finite");
    }
  }
}

// The analytic cost function, or its numeric twin over the very same
// object; `kept` (optional) gets the analytic one, whose reference
// SetReference moves.
template <typename Analytic>
ceres::CostFunction* Choose(JacobianMode mode,
                            std::unique_ptr<Analytic> analytic,
                            Analytic** kept = nullptr) {
  if (kept != nullptr) *kept = analytic.get();
  if (mode == JacobianMode::kAnalytic) return analytic.release();
  return NumericTwinOf(std::shared_ptr<const Analytic>(std::move(analytic)))
      .release();
}

std::array<double, 3> PositionOf(const Mesh& mesh, int v) {
  return {mesh.positions[3 * v], mesh.positions[3 * v + 1],
          mesh.positions[3 * v + 2]};
}

// Eq. 7's reference of face f: its inner angles and w = sqrt(k A_f).
std::pair<std::array<double, 3>, double> ConformalReference(
    const Mesh& reference, const std::array<int, 3>& f, double k_metric) {
  std::array<double, 3> angles;
  for (int j = 0; j < 3; ++j)
    angles[j] = CornerAngle(reference.vertex(f[j]),
                            reference.vertex(f[(j + 1) % 3]),
                            reference.vertex(f[(j + 2) % 3]));
  const double area = TriangleArea(reference.vertex(f[0]),
                                   reference.vertex(f[1]),
                                   reference.vertex(f[2]));
  return {angles, std::sqrt(k_metric * area)};
}

// Eq. 6's reference of edge e: its length and w = sqrt(k A_e), A_e a third
// of the adjacent faces' areas.
std::pair<double, double> IsometricReference(const Mesh& reference,
                                             const TopologyEdge& e,
                                             double k_metric) {
  double area = TriangleArea(reference.vertex(e.from), reference.vertex(e.to),
                             reference.vertex(e.opposite0));
  if (!e.is_boundary())
    area += TriangleArea(reference.vertex(e.to), reference.vertex(e.from),
                         reference.vertex(e.opposite1));
  const double length =
      (reference.vertex(e.to) - reference.vertex(e.from)).norm();
  return {length, std::sqrt(k_metric * area / 3)};
}

// The hinge barrier's onset, before the edge's limit; the bends that need
// one (within kHingeWatch of the limit), and those a new problem gives one,
// so that a few outer iterations' bending finds it there.
constexpr double kHingeOnset = kPi / 6;
constexpr double kHingeWatch = kPi / 3;
constexpr double kHingeBuildWatch = kPi / 2;

// ½ |r|² of one cost function at the buffer's positions of `vertices`.
double CostAt(const ceres::CostFunction& cost, const double* x,
              const std::vector<int>& vertices) {
  thread_local std::vector<const double*> parameters;
  thread_local std::vector<double> residuals;
  parameters.clear();
  for (int v : vertices) parameters.push_back(x + 3 * v);
  residuals.resize(cost.num_residuals());
  if (!cost.Evaluate(parameters.data(), residuals.data(), nullptr))
    return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (double r : residuals) sum += r * r;
  return sum / 2;
}

}  // namespace

// The cost functions whose reference SetReference rewrites, as AddTo made
// them, and the edges (with their limits) that got a hinge barrier.
struct ReferenceTerms {
  std::vector<CurvatureCostFunction*> curvature;
  std::vector<ConformalCostFunction*> conformal;  ///< per face
  std::vector<IsometricCostFunction*> isometric;  ///< per edge
  std::vector<std::pair<int, DisplacementCostFunction*>> displacement;
  /// By edge index, ascending.
  std::vector<std::pair<int, HingeBarrierCostFunction*>> hinges;
};

double HingeAngle(const Mesh& mesh, const TopologyEdge& e) {
  const Eigen::Vector3d n0 =
      (mesh.vertex(e.to) - mesh.vertex(e.from))
          .cross(mesh.vertex(e.opposite0) - mesh.vertex(e.from));
  const Eigen::Vector3d n1 =
      (mesh.vertex(e.from) - mesh.vertex(e.to))
          .cross(mesh.vertex(e.opposite1) - mesh.vertex(e.to));
  return AngleBetween(n0, n1);
}

double FoldLimit(double input_angle, double fold_angle) {
  // Never below what the input already has: a mesh folded there (a scan's
  // spike) must still be a valid start.
  return std::min(std::max(fold_angle, input_angle + kPi / 18), kPi);
}

namespace {

void CheckOptions(const ShapeEnergyOptions& options) {
  if (!(options.curvature_weight >= 0) || !(options.metric_weight >= 0) ||
      !(options.displacement_weight >= 0) ||
      !(options.angle_barrier_weight >= 0) ||
      !std::isfinite(options.angle_barrier_weight) ||
      !(options.hinge_barrier_weight >= 0) ||
      !std::isfinite(options.hinge_barrier_weight))
    throw InvalidInputError("shape energy: weights must not be negative");
  if (!(options.fold_angle_degrees > 0 && options.fold_angle_degrees < 180))
    throw InvalidInputError(
        "shape energy: the fold angle must lie in (0°, 180°)");
  if (!(options.floor_angle_degrees > 0 && options.floor_angle_degrees < 60))
    throw InvalidInputError(
        "shape energy: the floor angle must lie in (0°, 60°)");
}

}  // namespace

ShapeEnergy::ShapeEnergy(const Mesh& mesh, MultiScaleTargets targets,
                         const ShapeEnergyOptions& options)
    : mesh_(mesh), targets_(std::move(targets)), options_(options) {
  CheckTargets(mesh_, targets_);
  CheckOptions(options);
  topology_ = std::make_shared<const MeshTopology>(BuildTopology(mesh_));
  // Regions and original curvatures per target scale: topology, kept fixed.
  for (const TargetField& t : targets_) {
    regions_.push_back(std::make_shared<const RegionSet>(
        BuildRegions(mesh_, *topology_, t.radius, options_.region_reach)));
    original_.push_back(ComputeCurvatureField(
        mesh_, *topology_, *regions_.back(), options_.principal_rule));
  }
  cells_ =
      std::make_shared<const RegionSet>(BuildRegions(mesh_, *topology_, 0));
  areas_ = ComputeCurvatureField(mesh_, *topology_, *cells_).area;
  referenced_.assign(mesh_.num_vertices(), false);
  for (const auto& f : mesh_.faces)
    for (int v : f) referenced_[v] = true;
  SetWeights();
  SetAngleLimits();
  SetFoldLimits();
}

void ShapeEnergy::SetWeights() {
  double total_area = 0;
  int referenced_count = 0;
  for (int v = 0; v < mesh_.num_vertices(); ++v) {
    total_area += areas_[v];
    referenced_count += referenced_[v];
  }
  k_curvature_ = options_.curvature_weight;
  k_metric_ = options_.metric_weight / total_area;
  k_displacement_ =
      options_.displacement_weight / (referenced_count * total_area);
  k_barrier_ = mesh_.faces.empty()
                   ? 0
                   : options_.angle_barrier_weight / mesh_.faces.size();
  int interior_edges = 0;
  for (const TopologyEdge& e : topology_->edges)
    interior_edges += !e.is_boundary();
  k_hinge_ =
      interior_edges == 0 ? 0 : options_.hinge_barrier_weight / interior_edges;
}

// Each corner's floor: the option's, or the corner's own angle (or its
// supplement: sin α is what the barrier sees) when the mesh has it smaller.
// The sliver wall: min(5°, half the mesh's thinnest corner).
void ShapeEnergy::SetAngleLimits() {
  const double floor = options_.floor_angle_degrees * kPi / 180;
  std::vector<std::array<double, 3>> thinnest(mesh_.faces.size());
  double mesh_thinnest = kPi;
  for (std::size_t i = 0; i < mesh_.faces.size(); ++i) {
    const auto& f = mesh_.faces[i];
    for (int j = 0; j < 3; ++j) {
      const double angle =
          CornerAngle(mesh_.vertex(f[j]), mesh_.vertex(f[(j + 1) % 3]),
                      mesh_.vertex(f[(j + 2) % 3]));
      thinnest[i][j] = std::min(angle, kPi - angle);
      mesh_thinnest = std::min(mesh_thinnest, thinnest[i][j]);
    }
  }
  const double wall =
      std::min(kSliverAngleDegrees * kPi / 180, mesh_thinnest / 2);
  for (const auto& corners : thinnest) {
    std::array<double, 3> angles;
    for (int j = 0; j < 3; ++j)
      angles[j] = std::max(std::min(floor, corners[j]), 1e-9);
    floor_angles_.push_back(angles);
    sliver_angles_.push_back({wall, wall, wall});
  }
}

void ShapeEnergy::SetFoldLimits() {
  const double fold = options_.fold_angle_degrees * kPi / 180;
  face_hinges_.assign(mesh_.faces.size(), FaceHinges{});
  for (const TopologyEdge& e : topology_->edges) {
    fold_limits_.push_back(
        e.is_boundary() ? kPi : FoldLimit(HingeAngle(mesh_, e), fold));
    if (e.is_boundary()) continue;
    // Each face's corner j runs edge (j, j + 1): face0 runs from → to.
    for (const auto& [face, apex, start] :
         {std::tuple<int, int, int>{e.face0, e.opposite1, e.from},
          std::tuple<int, int, int>{e.face1, e.opposite0, e.to}}) {
      const auto& corners = mesh_.faces[face];
      const int j = static_cast<int>(
          std::find(corners.begin(), corners.end(), start) - corners.begin());
      face_hinges_[face].apex[j] = apex;
      face_hinges_[face].limit[j] = fold_limits_.back();
    }
  }
}

std::unique_ptr<MeshFoldGuard> ShapeEnergy::MakeFoldGuard(
    const double* positions, std::shared_ptr<std::atomic<int>> refusals) const {
  std::vector<MeshFoldGuard::Face> faces(mesh_.faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    faces[f] = {mesh_.faces[f], face_hinges_[f].apex, face_hinges_[f].limit};
  return std::make_unique<MeshFoldGuard>(faces, positions, std::move(refusals));
}

EnergyBlocks ShapeEnergy::AddTo(ceres::Problem& problem,
                                double* positions) const {
  return AddTo(problem, positions, mesh_);
}

// The angle barrier and the fold guard: both measured against the mesh
// itself, whatever the reference.
void ShapeEnergy::AddTriangleGuards(ceres::Problem& problem, double* x,
                                    bool per_face_guards,
                                    EnergyBlocks& blocks) const {
  const JacobianMode mode = options_.jacobian;
  if (k_barrier_ > 0) {
    const double w = std::sqrt(k_barrier_);
    for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
      const auto& face = mesh_.faces[f];
      ceres::CostFunction* cost =
          Choose(mode, std::make_unique<AngleBarrierCostFunction>(
                           floor_angles_[f], w, sliver_angles_[f]));
      blocks.barrier.push_back(problem.AddResidualBlock(
          cost, nullptr, &x[3 * face[0]], &x[3 * face[1]], &x[3 * face[2]]));
    }
  }
  if (options_.fold_guard && per_face_guards) {
    for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
      const FaceHinges& hinges = face_hinges_[f];
      std::vector<double*> corners;
      for (int v : mesh_.faces[f]) corners.push_back(&x[3 * v]);
      std::array<int, 3> apex_blocks{-1, -1, -1};
      for (int j = 0; j < 3; ++j) {
        if (hinges.apex[j] < 0) continue;
        double* apex = &x[3 * hinges.apex[j]];
        apex_blocks[j] = static_cast<int>(
            std::find(corners.begin(), corners.end(), apex) - corners.begin());
        if (apex_blocks[j] == static_cast<int>(corners.size()))
          corners.push_back(apex);
      }
      blocks.guard.push_back(problem.AddResidualBlock(
          new FoldGuard(apex_blocks, hinges.limit,
                        static_cast<int>(corners.size()),
                        blocks.guard_refusals),
          nullptr, corners));
    }
  }
}

EnergyBlocks ShapeEnergy::AddTo(ceres::Problem& problem, double* x,
                                const Mesh& reference, bool per_face_guards,
                                double metric_scale) const {
  if (reference.num_vertices() != mesh_.num_vertices() ||
      reference.faces != mesh_.faces)
    throw InvalidInputError(
        "shape energy: the reference shape has other vertices or faces than "
        "the mesh");
  EnergyBlocks blocks;
  blocks.reference_terms = std::make_shared<ReferenceTerms>();
  AddCurvatureTerms(problem, x, reference, blocks);
  AddMetricTerms(problem, x, reference, metric_scale, blocks);
  AddTriangleGuards(problem, x, per_face_guards, blocks);
  AddHingeBarriers(problem, x, reference, blocks);
  AddDisplacementTerms(problem, x, reference, blocks);
  return blocks;
}

// The edges the reference bends within `watch` of their fold limit. A
// problem gives a hinge barrier to those within 90°; the others cannot
// reach the barrier's onset, 30° before the limit, in a few outer
// iterations' steps, and leaving them out keeps the Jacobian as it is on a
// mesh with no sharp bends. A reference that bends an edge within 60° of
// its limit needs a barrier there (SetReference). Edges whose limit is a
// full fold (the input is folded there) have nothing to keep away from.
std::vector<int> ShapeEnergy::HingeEdges(const Mesh& reference,
                                         double watch) const {
  std::vector<int> hinges;
  if (k_hinge_ <= 0) return hinges;
  for (std::size_t i = 0; i < topology_->edges.size(); ++i) {
    const TopologyEdge& e = topology_->edges[i];
    if (e.is_boundary()) continue;
    const double limit = HingeLimit(reference, static_cast<int>(i));
    if (limit >= kPi * (1 - 1e-9) ||
        !(HingeAngle(reference, e) > limit - watch))
      continue;
    hinges.push_back(static_cast<int>(i));
  }
  return hinges;
}

// The guard lets a single edge of a face pass its limit; such an edge gets
// a limit beyond its bend in the reference, as the input's sharp edges do.
double ShapeEnergy::HingeLimit(const Mesh& reference, int edge) const {
  return std::max(fold_limits_[edge],
                  FoldLimit(HingeAngle(reference, topology_->edges[edge]), 0));
}

void ShapeEnergy::AddHingeBarriers(ceres::Problem& problem, double* x,
                                   const Mesh& reference,
                                   EnergyBlocks& blocks) const {
  const double w = std::sqrt(k_hinge_);
  for (const int edge : HingeEdges(reference, kHingeBuildWatch)) {
    const TopologyEdge& e = topology_->edges[edge];
    const double limit = HingeLimit(reference, edge);
    HingeBarrierCostFunction* kept = nullptr;
    ceres::CostFunction* cost =
        Choose(options_.jacobian,
               std::make_unique<HingeBarrierCostFunction>(
                   limit - kHingeOnset, limit, w),
               &kept);
    blocks.reference_terms->hinges.emplace_back(edge, kept);
    blocks.hinge_barrier.push_back(
        problem.AddResidualBlock(cost, nullptr, &x[3 * e.from], &x[3 * e.to],
                                 &x[3 * e.opposite0], &x[3 * e.opposite1]));
  }
}

std::vector<double> ShapeEnergy::CurvatureAreasOf(const Mesh& reference) const {
  return options_.curvature_areas == CurvatureAreas::kInput
             ? areas_
             : BarycentricAreas(reference);
}

// Eq. 5 at every target, weighted by the reference's cell area.
void ShapeEnergy::AddCurvatureTerms(ceres::Problem& problem, double* x,
                                    const Mesh& reference,
                                    EnergyBlocks& blocks) const {
  const std::vector<double> reference_areas = CurvatureAreasOf(reference);
  for (std::size_t s = 0; s < targets_.size(); ++s) {
    const TargetField& t = targets_[s];
    const RegionSet& regions = *regions_[s];
    for (int v = 0; v < mesh_.num_vertices(); ++v) {
      if (t.mask[v] == 0 || regions.num_dependencies(v) == 0) continue;
      const double w = std::sqrt(k_curvature_ * reference_areas[v]);
      CurvatureCostFunction* kept = nullptr;
      ceres::CostFunction* cost = Choose(
          options_.jacobian,
          std::make_unique<CurvatureCostFunction>(topology_, regions_[s], v,
                                                  t.k1[v], t.k2[v], t.mask[v],
                                                  w, options_.principal_rule),
          &kept);
      blocks.reference_terms->curvature.push_back(kept);
      blocks.curvature.push_back(problem.AddResidualBlock(
          cost, nullptr, CurvatureParameterBlocks(regions, v, x)));
    }
  }
}

// Eq. 7 per face (conformal: the reference's inner angles, weighted by the
// face's area) or Eq. 6 per edge (isometric: its length, weighted by a third
// of the adjacent faces' areas).
void ShapeEnergy::AddMetricTerms(ceres::Problem& problem, double* x,
                                 const Mesh& reference, double metric_scale,
                                 EnergyBlocks& blocks) const {
  const JacobianMode mode = options_.jacobian;
  const double k_metric = metric_scale * k_metric_;
  ReferenceTerms& kept = *blocks.reference_terms;
  if (options_.metric == MetricTerm::kConformal) {
    for (const auto& f : reference.faces) {
      const auto [angles, w] = ConformalReference(reference, f, k_metric);
      kept.conformal.push_back(nullptr);
      ceres::CostFunction* cost =
          Choose(mode, std::make_unique<ConformalCostFunction>(angles, w),
                 &kept.conformal.back());
      blocks.metric.push_back(problem.AddResidualBlock(
          cost, nullptr, &x[3 * f[0]], &x[3 * f[1]], &x[3 * f[2]]));
    }
    return;
  }
  for (const TopologyEdge& e : topology_->edges) {
    const auto [length, w] = IsometricReference(reference, e, k_metric);
    kept.isometric.push_back(nullptr);
    ceres::CostFunction* cost =
        Choose(mode, std::make_unique<IsometricCostFunction>(length, w),
               &kept.isometric.back());
    blocks.metric.push_back(
        problem.AddResidualBlock(cost, nullptr, &x[3 * e.from], &x[3 * e.to]));
  }
}

// Eq. 8: every used vertex held to its reference position.
void ShapeEnergy::AddDisplacementTerms(ceres::Problem& problem, double* x,
                                       const Mesh& reference,
                                       EnergyBlocks& blocks) const {
  for (int v = 0; v < mesh_.num_vertices(); ++v) {
    if (!referenced_[v]) continue;
    const double w = std::sqrt(k_displacement_);
    DisplacementCostFunction* kept = nullptr;
    ceres::CostFunction* cost = Choose(
        options_.jacobian,
        std::make_unique<DisplacementCostFunction>(PositionOf(reference, v), w),
        &kept);
    blocks.reference_terms->displacement.emplace_back(v, kept);
    blocks.displacement.push_back(
        problem.AddResidualBlock(cost, nullptr, &x[3 * v]));
  }
}

bool ShapeEnergy::SetReference(const EnergyBlocks& blocks,
                               const Mesh& reference, double metric_scale,
                               double* cost_change) const {
  if (blocks.reference_terms == nullptr)
    throw InvalidInputError(
        "shape energy: SetReference needs the blocks AddTo returned");
  if (reference.num_vertices() != mesh_.num_vertices() ||
      reference.faces != mesh_.faces)
    throw InvalidInputError(
        "shape energy: the reference shape has other vertices or faces than "
        "the mesh");
  const ReferenceTerms& kept = *blocks.reference_terms;
  // An edge the reference bends towards its limit needs a barrier the
  // problem may not have; those it has stay (costing nothing while their
  // bend is below the onset) and follow the reference's limits.
  std::vector<int> have;
  for (const auto& hinge : kept.hinges) have.push_back(hinge.first);
  const std::vector<int> need = HingeEdges(reference, kHingeWatch);
  if (!std::includes(have.begin(), have.end(), need.begin(), need.end()))
    return false;
  // The change at the reference's own positions: the hinge barriers' as
  // their ranges move, the curvature terms' as their weights scale; the
  // metric and displacement terms vanish there after the move.
  const double* at = reference.positions.data();
  double change = 0;
  for (const auto& [edge, cost] : kept.hinges) {
    const TopologyEdge& e = topology_->edges[edge];
    const std::vector<int> corners = {e.from, e.to, e.opposite0, e.opposite1};
    if (cost_change != nullptr) change -= CostAt(*cost, at, corners);
    const double limit = HingeLimit(reference, edge);
    cost->SetRange(limit - kHingeOnset, limit);
    if (cost_change != nullptr) change += CostAt(*cost, at, corners);
  }
  const std::vector<double> areas = CurvatureAreasOf(reference);
  for (CurvatureCostFunction* cost : kept.curvature) {
    const double old_weight = cost->weight();
    const double weight = std::sqrt(k_curvature_ * areas[cost->vertex()]);
    const double before =
        cost_change != nullptr ? CostAt(*cost, at, cost->vertices()) : 0;
    cost->SetWeight(weight);
    if (cost_change == nullptr) continue;
    change += old_weight > 0
                  ? before * ((weight / old_weight) * (weight / old_weight) - 1)
                  : CostAt(*cost, at, cost->vertices());
  }
  const double k_metric = metric_scale * k_metric_;
  for (std::size_t f = 0; f < kept.conformal.size(); ++f) {
    const auto& face = mesh_.faces[f];
    if (cost_change != nullptr)
      change -= CostAt(*kept.conformal[f], at, {face[0], face[1], face[2]});
    const auto [angles, w] = ConformalReference(reference, face, k_metric);
    kept.conformal[f]->SetReference(angles, w);
  }
  for (std::size_t i = 0; i < kept.isometric.size(); ++i) {
    const TopologyEdge& e = topology_->edges[i];
    if (cost_change != nullptr)
      change -= CostAt(*kept.isometric[i], at, {e.from, e.to});
    const auto [length, w] = IsometricReference(reference, e, k_metric);
    kept.isometric[i]->SetReference(length, w);
  }
  for (const auto& [v, cost] : kept.displacement) {
    if (cost_change != nullptr) change -= CostAt(*cost, at, {v});
    cost->SetReference(PositionOf(reference, v));
  }
  if (cost_change != nullptr) *cost_change = change;
  return true;
}

Score ShapeEnergy::Evaluate(const double* positions) const {
  Mesh shape;
  shape.positions.assign(positions, positions + 3 * mesh_.num_vertices());
  shape.faces = mesh_.faces;
  std::vector<CurvatureField> achieved;
  for (const auto& regions : regions_)
    achieved.push_back(ComputeCurvatureField(shape, *topology_, *regions,
                                             options_.principal_rule));
  return ComputeScore(targets_, original_, achieved, areas_);
}

Score ShapeEnergy::BestScore(const std::vector<bool>& fixed,
                             int* unreachable) const {
  if (unreachable != nullptr) *unreachable = 0;
  std::vector<CurvatureField> best = original_;
  for (std::size_t s = 0; s < regions_.size(); ++s) {
    const RegionSet& regions = *regions_[s];
    const TargetField& t = targets_[s];
    for (int v = 0; v < mesh_.num_vertices(); ++v) {
      if (t.mask[v] == 0) continue;
      const int* deps = regions.dependencies_of(v);
      const bool moves = std::any_of(deps, deps + regions.num_dependencies(v),
                                     [&](int u) { return !fixed[u]; });
      if (moves) {
        if (t.mask[v] & kTargetK1) best[s].k1[v] = t.k1[v];
        if (t.mask[v] & kTargetK2) best[s].k2[v] = t.k2[v];
      } else if (unreachable != nullptr) {
        *unreachable +=
            ((t.mask[v] & kTargetK1) && t.k1[v] != original_[s].k1[v]) +
            ((t.mask[v] & kTargetK2) && t.k2[v] != original_[s].k2[v]);
      }
    }
  }
  return ComputeScore(targets_, original_, best, areas_);
}

double BlocksCost(ceres::Problem& problem,
                  const std::vector<ceres::ResidualBlockId>& blocks) {
  if (blocks.empty()) return 0;
  ceres::Problem::EvaluateOptions options;
  options.residual_blocks = blocks;
  double cost = 0;
  if (!problem.Evaluate(options, &cost, nullptr, nullptr, nullptr))
    return std::numeric_limits<double>::infinity();
  return cost;
}

std::vector<std::pair<std::string, double>> TermCosts(
    ceres::Problem& problem, const EnergyBlocks& blocks) {
  std::vector<std::pair<std::string, double>> costs;
  for (const auto& [name, ids] : blocks.Terms())
    costs.emplace_back(name, BlocksCost(problem, *ids));
  return costs;
}

}  // namespace cdsp
