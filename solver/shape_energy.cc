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
#include "cdsp/core/shape_sanity.h"
#include "cdsp/residuals/fold_guard.h"
#include "cdsp/solver/option_table.h"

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

}  // namespace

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

double CreaseLimit(double input_angle) {
  const double growth = kCreaseGrowthDegrees / kDegreesPerRadian;
  const double least = kCreaseDegrees / kDegreesPerRadian;
  return std::min(std::max(input_angle + growth, least), kPi);
}

ShapeEnergy::ShapeEnergy(const Mesh& mesh, MultiScaleTargets targets,
                         const ShapeEnergyOptions& options)
    : mesh_(mesh), targets_(std::move(targets)), options_(options) {
  CheckTargets(mesh_, targets_);
  CheckEnergyOptions(options);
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
  SetAngleLimits();
  SetFoldLimits();
  terms_ = EnergyTermList();
  for (const auto& term : terms_) term_weights_.push_back(term->Weight(*this));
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
    const double bend = e.is_boundary() ? 0 : HingeAngle(mesh_, e);
    fold_limits_.push_back(e.is_boundary() ? kPi : FoldLimit(bend, fold));
    // Beside a sliver an edge's bend turns over under any move of the
    // sliver's apex: no crease is judged there, and none is barred.
    const bool barred = options_.crease_barrier && JudgedForCreases(mesh_, e);
    crease_limits_.push_back(barred ? CreaseLimit(bend) : kPi);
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

EnergyBlocks ShapeEnergy::AddTo(ceres::Problem& problem, double* x,
                                const Mesh& reference, bool per_face_guards,
                                double metric_scale) const {
  CheckReference(reference);
  EnergyBlocks blocks;
  TermSetting setting(*this, reference);
  setting.per_face_guards = per_face_guards;
  setting.metric_scale = metric_scale;
  setting.guard_refusals = blocks.guard_refusals;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    setting.weight = term_weights_[i];
    blocks.terms.push_back(
        {terms_[i].get(), terms_[i]->AddTo(setting, problem, x)});
  }
  return blocks;
}

void ShapeEnergy::CheckReference(const Mesh& reference) const {
  if (reference.num_vertices() != mesh_.num_vertices() ||
      reference.faces != mesh_.faces)
    throw InvalidInputError(
        "shape energy: the reference shape has other vertices or faces than "
        "the mesh");
}

bool ShapeEnergy::SetReference(const EnergyBlocks& blocks,
                               const Mesh& reference, double metric_scale,
                               double* cost_change) const {
  if (blocks.terms.size() != terms_.size())
    throw InvalidInputError(
        "shape energy: SetReference needs the blocks AddTo returned");
  CheckReference(reference);
  TermSetting setting(*this, reference);
  setting.metric_scale = metric_scale;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    setting.weight = term_weights_[i];
    if (!blocks.terms[i].blocks->CanMoveTo(setting)) return false;
  }
  double change = 0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    setting.weight = term_weights_[i];
    blocks.terms[i].blocks->MoveTo(setting,
                                   cost_change != nullptr ? &change : nullptr);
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

const std::vector<ceres::ResidualBlockId>& EnergyBlocks::Of(
    const std::string& name) const {
  for (const Term& t : terms)
    if (name == t.term->name()) return t.blocks->ids;
  throw InvalidInputError("shape energy: no term called '" + name + "'");
}

std::vector<std::pair<const char*, const std::vector<ceres::ResidualBlockId>*>>
EnergyBlocks::Terms() const {
  std::vector<
      std::pair<const char*, const std::vector<ceres::ResidualBlockId>*>>
      named;
  for (const Term& t : terms)
    if (t.term->carries_energy())
      named.emplace_back(t.term->name(), &t.blocks->ids);
  return named;
}

std::vector<std::pair<std::string, double>> TermCosts(
    ceres::Problem& problem, const EnergyBlocks& blocks) {
  std::vector<std::pair<std::string, double>> costs;
  for (const auto& [name, ids] : blocks.Terms())
    costs.emplace_back(name, BlocksCost(problem, *ids));
  return costs;
}

}  // namespace cdsp
