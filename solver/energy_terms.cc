#include "cdsp/solver/energy_terms.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/residuals/angle_barrier_cost_function.h"
#include "cdsp/residuals/conformal_cost_function.h"
#include "cdsp/residuals/curvature_cost_function.h"
#include "cdsp/residuals/displacement_cost_function.h"
#include "cdsp/residuals/fold_guard.h"
#include "cdsp/residuals/hinge_barrier_cost_function.h"
#include "cdsp/residuals/isometric_cost_function.h"
#include "cdsp/solver/shape_energy.h"

namespace cdsp {

double EnergyTerm::Weight(const ShapeEnergy& energy) const {
  const WeightOption option = weight_option();
  const double divisor = Divisor(energy);
  return option.name == nullptr || !(divisor > 0)
             ? 0
             : energy.options().*option.member / divisor;
}

bool TermBlocks::CanMoveTo(const TermSetting&) const { return true; }
void TermBlocks::MoveTo(const TermSetting&, double*) {}

namespace {

// The analytic cost function, or its numeric twin over the very same
// object; `kept` (optional) gets the analytic one, whose reference MoveTo
// changes.
template <typename Analytic>
ceres::CostFunction* Choose(JacobianMode mode,
                            std::unique_ptr<Analytic> analytic,
                            Analytic** kept = nullptr) {
  if (kept != nullptr) *kept = analytic.get();
  if (mode == JacobianMode::kAnalytic) return analytic.release();
  return NumericTwinOf(std::shared_ptr<const Analytic>(std::move(analytic)))
      .release();
}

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

// The mesh's total area (σ's weights summed) and its number of vertices
// that belong to a face: the scales of the area integrals and the sum over
// vertices.
std::pair<double, int> AreaAndVertices(const ShapeEnergy& energy) {
  double total_area = 0;
  int referenced = 0;
  for (int v = 0; v < energy.mesh().num_vertices(); ++v) {
    total_area += energy.areas()[v];
    referenced += energy.referenced()[v];
  }
  return {total_area, referenced};
}

// Eq. 5 at every target, weighted by the reference's cell area (or the
// input's: CurvatureAreas); k = curvature_weight.
class CurvatureTerm : public EnergyTerm {
 public:
  WeightOption weight_option() const override {
    return {"curvature_weight", &ShapeEnergyOptions::curvature_weight,
            "Weight of the curvature term."};
  }
  const char* name() const override { return "curvature"; }
  std::unique_ptr<TermBlocks> AddTo(const TermSetting& s,
                                    ceres::Problem& problem,
                                    double* x) const override;

 private:
  class Blocks : public TermBlocks {
   public:
    void MoveTo(const TermSetting& s, double* cost_change) override;
    std::vector<CurvatureCostFunction*> costs;
  };
};

std::vector<double> CurvatureAreasOf(const TermSetting& s) {
  return s.energy.options().curvature_areas == CurvatureAreas::kInput
             ? s.energy.areas()
             : BarycentricAreas(s.reference);
}

std::unique_ptr<TermBlocks> CurvatureTerm::AddTo(const TermSetting& s,
                                                 ceres::Problem& problem,
                                                 double* x) const {
  auto blocks = std::make_unique<Blocks>();
  const ShapeEnergy& energy = s.energy;
  const std::vector<double> reference_areas = CurvatureAreasOf(s);
  for (std::size_t scale = 0; scale < energy.targets().size(); ++scale) {
    const TargetField& t = energy.targets()[scale];
    const auto& regions = energy.target_regions()[scale];
    for (int v = 0; v < energy.mesh().num_vertices(); ++v) {
      if (t.mask[v] == 0 || regions->num_dependencies(v) == 0) continue;
      const double w = std::sqrt(s.weight * reference_areas[v]);
      CurvatureCostFunction* kept = nullptr;
      ceres::CostFunction* cost =
          Choose(energy.options().jacobian,
                 std::make_unique<CurvatureCostFunction>(
                     energy.shared_topology(), regions, v, t.k1[v], t.k2[v],
                     t.mask[v], w, energy.options().principal_rule),
                 &kept);
      blocks->costs.push_back(kept);
      blocks->ids.push_back(problem.AddResidualBlock(
          cost, nullptr, CurvatureParameterBlocks(*regions, v, x)));
    }
  }
  return blocks;
}

// The weights follow the reference's areas; the residuals scale with them.
void CurvatureTerm::Blocks::MoveTo(const TermSetting& s, double* cost_change) {
  const double* at = s.reference.positions.data();
  const std::vector<double> areas = CurvatureAreasOf(s);
  for (CurvatureCostFunction* cost : costs) {
    const double old_weight = cost->weight();
    const double weight = std::sqrt(s.weight * areas[cost->vertex()]);
    const double before =
        cost_change != nullptr ? CostAt(*cost, at, cost->vertices()) : 0;
    cost->SetWeight(weight);
    if (cost_change == nullptr) continue;
    *cost_change +=
        old_weight > 0
            ? before * ((weight / old_weight) * (weight / old_weight) - 1)
            : CostAt(*cost, at, cost->vertices());
  }
}

// Eq. 7's reference of face f: its inner angles and w = sqrt(k A_f).
std::pair<std::array<double, 3>, double> ConformalReference(
    const Mesh& reference, const std::array<int, 3>& f, double k_metric) {
  std::array<double, 3> angles;
  for (int j = 0; j < 3; ++j)
    angles[j] =
        CornerAngle(reference.vertex(f[j]), reference.vertex(f[(j + 1) % 3]),
                    reference.vertex(f[(j + 2) % 3]));
  const double area = TriangleArea(
      reference.vertex(f[0]), reference.vertex(f[1]), reference.vertex(f[2]));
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

// Eq. 7 per face (conformal: the reference's inner angles, weighted by the
// face's area) or Eq. 6 per edge (isometric: its length, weighted by a
// third of the adjacent faces' areas); k = metric_weight / S.
class MetricEnergyTerm : public EnergyTerm {
 public:
  WeightOption weight_option() const override {
    return {"metric_weight", &ShapeEnergyOptions::metric_weight,
            "Weight of the metric term (relative to the mesh's area)."};
  }
  const char* name() const override { return "metric"; }
  double Divisor(const ShapeEnergy& energy) const override {
    return AreaAndVertices(energy).first;
  }
  std::unique_ptr<TermBlocks> AddTo(const TermSetting& s,
                                    ceres::Problem& problem,
                                    double* x) const override;

 private:
  class Blocks : public TermBlocks {
   public:
    void MoveTo(const TermSetting& s, double* cost_change) override;
    std::vector<ConformalCostFunction*> conformal;  ///< per face
    std::vector<IsometricCostFunction*> isometric;  ///< per edge
  };
};

std::unique_ptr<TermBlocks> MetricEnergyTerm::AddTo(const TermSetting& s,
                                                    ceres::Problem& problem,
                                                    double* x) const {
  auto blocks = std::make_unique<Blocks>();
  const JacobianMode mode = s.energy.options().jacobian;
  const double k_metric = s.metric_scale * s.weight;
  const Mesh& reference = s.reference;
  if (s.energy.options().metric == MetricTerm::kConformal) {
    for (const auto& f : reference.faces) {
      const auto [angles, w] = ConformalReference(reference, f, k_metric);
      blocks->conformal.push_back(nullptr);
      ceres::CostFunction* cost =
          Choose(mode, std::make_unique<ConformalCostFunction>(angles, w),
                 &blocks->conformal.back());
      blocks->ids.push_back(problem.AddResidualBlock(
          cost, nullptr, &x[3 * f[0]], &x[3 * f[1]], &x[3 * f[2]]));
    }
    return blocks;
  }
  for (const TopologyEdge& e : s.energy.topology().edges) {
    const auto [length, w] = IsometricReference(reference, e, k_metric);
    blocks->isometric.push_back(nullptr);
    ceres::CostFunction* cost =
        Choose(mode, std::make_unique<IsometricCostFunction>(length, w),
               &blocks->isometric.back());
    blocks->ids.push_back(
        problem.AddResidualBlock(cost, nullptr, &x[3 * e.from], &x[3 * e.to]));
  }
  return blocks;
}

// The term vanishes at its reference: the change is minus its cost there.
void MetricEnergyTerm::Blocks::MoveTo(const TermSetting& s,
                                      double* cost_change) {
  const double* at = s.reference.positions.data();
  const double k_metric = s.metric_scale * s.weight;
  for (std::size_t f = 0; f < conformal.size(); ++f) {
    const auto& face = s.energy.mesh().faces[f];
    if (cost_change != nullptr)
      *cost_change -= CostAt(*conformal[f], at, {face[0], face[1], face[2]});
    const auto [angles, w] = ConformalReference(s.reference, face, k_metric);
    conformal[f]->SetReference(angles, w);
  }
  for (std::size_t i = 0; i < isometric.size(); ++i) {
    const TopologyEdge& e = s.energy.topology().edges[i];
    if (cost_change != nullptr)
      *cost_change -= CostAt(*isometric[i], at, {e.from, e.to});
    const auto [length, w] = IsometricReference(s.reference, e, k_metric);
    isometric[i]->SetReference(length, w);
  }
}

// Not the paper's: keeps every corner away from slivers, measured against
// the mesh itself whatever the reference (AngleBarrierCostFunction);
// k = angle_barrier_weight / F, a mean over faces, so that a sliver's small
// area does not make it cheap.
class AngleBarrierTerm : public EnergyTerm {
 public:
  WeightOption weight_option() const override {
    return {"angle_barrier_weight", &ShapeEnergyOptions::angle_barrier_weight,
            "Weight of the angle barrier that keeps triangles away from "
            "slivers (0: none)."};
  }
  const char* name() const override { return "angle_barrier"; }
  double Divisor(const ShapeEnergy& energy) const override {
    return static_cast<double>(energy.mesh().faces.size());
  }
  std::unique_ptr<TermBlocks> AddTo(const TermSetting& s,
                                    ceres::Problem& problem,
                                    double* x) const override {
    auto blocks = std::make_unique<TermBlocks>();
    if (!(s.weight > 0)) return blocks;
    const double w = std::sqrt(s.weight);
    const ShapeEnergy& energy = s.energy;
    for (std::size_t f = 0; f < energy.mesh().faces.size(); ++f) {
      const auto& face = energy.mesh().faces[f];
      ceres::CostFunction* cost =
          Choose(energy.options().jacobian,
                 std::make_unique<AngleBarrierCostFunction>(
                     energy.floor_angles()[f], w, energy.sliver_angles()[f]));
      blocks->ids.push_back(problem.AddResidualBlock(
          cost, nullptr, &x[3 * face[0]], &x[3 * face[1]], &x[3 * face[2]]));
    }
    return blocks;
  }
};

// A FoldGuard per face (unless the caller guards the whole mesh at once):
// its residuals are zero or fail, so it carries no energy.
class FoldGuardTerm : public EnergyTerm {
 public:
  const char* name() const override { return "fold_guard"; }
  bool carries_energy() const override { return false; }
  std::unique_ptr<TermBlocks> AddTo(const TermSetting& s,
                                    ceres::Problem& problem,
                                    double* x) const override;
};

std::unique_ptr<TermBlocks> FoldGuardTerm::AddTo(const TermSetting& s,
                                                 ceres::Problem& problem,
                                                 double* x) const {
  auto blocks = std::make_unique<TermBlocks>();
  if (!s.energy.options().fold_guard || !s.per_face_guards) return blocks;
  const Mesh& mesh = s.energy.mesh();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const ShapeEnergy::FaceHinges& hinges = s.energy.face_hinges()[f];
    std::vector<double*> corners;
    for (int v : mesh.faces[f]) corners.push_back(&x[3 * v]);
    std::array<int, 3> apex_blocks{-1, -1, -1};
    for (int j = 0; j < 3; ++j) {
      if (hinges.apex[j] < 0) continue;
      double* apex = &x[3 * hinges.apex[j]];
      apex_blocks[j] = static_cast<int>(
          std::find(corners.begin(), corners.end(), apex) - corners.begin());
      if (apex_blocks[j] == static_cast<int>(corners.size()))
        corners.push_back(apex);
    }
    blocks->ids.push_back(problem.AddResidualBlock(
        new FoldGuard(apex_blocks, hinges.limit,
                      static_cast<int>(corners.size()), s.guard_refusals),
        nullptr, corners));
  }
  return blocks;
}

// The hinge barrier's onset, before the edge's limit; the bends that need
// one (within kHingeWatch of the fold limit), and those a new problem gives
// one, so that a few outer iterations' bending finds it there. The crease
// limits need every edge: a flat sheet's first step can fold an edge from
// 0° past 50° (a blade along a ridge of high targets), and an edge with a
// barrier costs no more in the factorization (its four corners are already
// coupled through the curvature term).
constexpr double kHingeOnset = kPi / 6;
constexpr double kHingeWatch = kPi / 3;
constexpr double kHingeBuildWatch = kPi / 2;

// An edge's two limits, the barrier's being the lower. The guard lets a
// single edge of a face pass its fold limit; such an edge gets a limit
// beyond its bend in the reference, as the input's sharp edges do. The
// crease limit moves only for a reference already past it (a carried
// start): moved whenever the reference neared it, it would creep outwards
// by an outer iteration's bending each time.
struct HingeLimits {
  double bend;  ///< in the reference
  double fold, crease;
  double barrier() const { return std::min(fold, crease); }
};
HingeLimits LimitsOf(const TermSetting& s, int edge) {
  const double bend = HingeAngle(s.reference, s.energy.topology().edges[edge]);
  const double crease = s.energy.crease_limits()[edge];
  return {bend, std::max(s.energy.fold_limits()[edge], FoldLimit(bend, 0)),
          bend < crease ? crease : FoldLimit(bend, 0)};
}

// The edges with a crease limit, and those the reference bends within
// `watch` of their fold limit. A problem gives a hinge barrier to those
// within kHingeBuildWatch; the others cannot reach the barrier's onset, 30°
// before the limit, in a few outer iterations' steps, and leaving them out
// keeps the Jacobian as it is on a mesh with no sharp bends. A reference
// that bends an edge within kHingeWatch needs a barrier there (CanMoveTo).
// Edges whose limit is a full fold (the input is folded there) have nothing
// to keep away from.
std::vector<int> HingeEdges(const TermSetting& s, double watch) {
  std::vector<int> hinges;
  if (!(s.weight > 0)) return hinges;
  const auto& edges = s.energy.topology().edges;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].is_boundary()) continue;
    const HingeLimits limits = LimitsOf(s, static_cast<int>(i));
    const bool watched =
        limits.crease < kPi || limits.bend > limits.fold - watch;
    if (watched && limits.barrier() < kPi * (1 - 1e-9))
      hinges.push_back(static_cast<int>(i));
  }
  return hinges;
}

// Per interior edge that the reference bends near its fold limit, a
// smooth cost from 30° before the limit on (HingeBarrierCostFunction);
// k = hinge_barrier_weight / E, E the interior edges.
class HingeBarrierTerm : public EnergyTerm {
 public:
  WeightOption weight_option() const override {
    return {"hinge_barrier_weight", &ShapeEnergyOptions::hinge_barrier_weight,
            "Weight of the hinge barrier, a smooth cost on edges bent within "
            "30° of the fold limit (0: none)."};
  }
  const char* name() const override { return "hinge_barrier"; }
  double Divisor(const ShapeEnergy& energy) const override;
  std::unique_ptr<TermBlocks> AddTo(const TermSetting& s,
                                    ceres::Problem& problem,
                                    double* x) const override;

 private:
  class Blocks : public TermBlocks {
   public:
    bool CanMoveTo(const TermSetting& s) const override;
    void MoveTo(const TermSetting& s, double* cost_change) override;
    /// By edge index, ascending.
    std::vector<std::pair<int, HingeBarrierCostFunction*>> hinges;
  };
};

double HingeBarrierTerm::Divisor(const ShapeEnergy& energy) const {
  int interior_edges = 0;
  for (const TopologyEdge& e : energy.topology().edges)
    interior_edges += !e.is_boundary();
  return interior_edges;
}

std::unique_ptr<TermBlocks> HingeBarrierTerm::AddTo(const TermSetting& s,
                                                    ceres::Problem& problem,
                                                    double* x) const {
  auto blocks = std::make_unique<Blocks>();
  const double w = std::sqrt(s.weight);
  for (const int edge : HingeEdges(s, kHingeBuildWatch)) {
    const TopologyEdge& e = s.energy.topology().edges[edge];
    const HingeLimits limits = LimitsOf(s, edge);
    HingeBarrierCostFunction* kept = nullptr;
    ceres::CostFunction* cost =
        Choose(s.energy.options().jacobian,
               std::make_unique<HingeBarrierCostFunction>(
                   limits.barrier() - kHingeOnset, limits.barrier(), w),
               &kept);
    blocks->hinges.emplace_back(edge, kept);
    blocks->ids.push_back(
        problem.AddResidualBlock(cost, nullptr, &x[3 * e.from], &x[3 * e.to],
                                 &x[3 * e.opposite0], &x[3 * e.opposite1]));
  }
  return blocks;
}

// An edge the reference bends towards its limit needs a barrier the
// problem may not have.
bool HingeBarrierTerm::Blocks::CanMoveTo(const TermSetting& s) const {
  std::vector<int> have;
  for (const auto& hinge : hinges) have.push_back(hinge.first);
  const std::vector<int> need = HingeEdges(s, kHingeWatch);
  return std::includes(have.begin(), have.end(), need.begin(), need.end());
}

// The barriers stay (costing nothing while their bend is below the onset)
// and take the reference's limits; their cost changes with their ranges.
void HingeBarrierTerm::Blocks::MoveTo(const TermSetting& s,
                                      double* cost_change) {
  const double* at = s.reference.positions.data();
  for (const auto& [edge, cost] : hinges) {
    const TopologyEdge& e = s.energy.topology().edges[edge];
    const std::vector<int> corners = {e.from, e.to, e.opposite0, e.opposite1};
    if (cost_change != nullptr) *cost_change -= CostAt(*cost, at, corners);
    const HingeLimits limits = LimitsOf(s, edge);
    cost->SetRange(limits.barrier() - kHingeOnset, limits.barrier());
    if (cost_change != nullptr) *cost_change += CostAt(*cost, at, corners);
  }
}

// Eq. 8: every used vertex held to its reference position;
// k = displacement_weight / (n S).
class DisplacementTerm : public EnergyTerm {
 public:
  WeightOption weight_option() const override {
    return {"displacement_weight", &ShapeEnergyOptions::displacement_weight,
            "Weight of the displacement term (relative to area and size)."};
  }
  const char* name() const override { return "displacement"; }
  double Divisor(const ShapeEnergy& energy) const override {
    const auto [total_area, referenced] = AreaAndVertices(energy);
    return referenced * total_area;
  }
  std::unique_ptr<TermBlocks> AddTo(const TermSetting& s,
                                    ceres::Problem& problem,
                                    double* x) const override;

 private:
  class Blocks : public TermBlocks {
   public:
    void MoveTo(const TermSetting& s, double* cost_change) override;
    std::vector<std::pair<int, DisplacementCostFunction*>> costs;
  };
};

std::array<double, 3> PositionOf(const Mesh& mesh, int v) {
  return {mesh.positions[3 * v], mesh.positions[3 * v + 1],
          mesh.positions[3 * v + 2]};
}

std::unique_ptr<TermBlocks> DisplacementTerm::AddTo(const TermSetting& s,
                                                    ceres::Problem& problem,
                                                    double* x) const {
  auto blocks = std::make_unique<Blocks>();
  const double w = std::sqrt(s.weight);
  for (int v = 0; v < s.energy.mesh().num_vertices(); ++v) {
    if (!s.energy.referenced()[v]) continue;
    DisplacementCostFunction* kept = nullptr;
    ceres::CostFunction* cost =
        Choose(s.energy.options().jacobian,
               std::make_unique<DisplacementCostFunction>(
                   PositionOf(s.reference, v), w),
               &kept);
    blocks->costs.emplace_back(v, kept);
    blocks->ids.push_back(problem.AddResidualBlock(cost, nullptr, &x[3 * v]));
  }
  return blocks;
}

// The term vanishes at its reference: the change is minus its cost there.
void DisplacementTerm::Blocks::MoveTo(const TermSetting& s,
                                      double* cost_change) {
  const double* at = s.reference.positions.data();
  for (const auto& [v, cost] : costs) {
    if (cost_change != nullptr) *cost_change -= CostAt(*cost, at, {v});
    cost->SetReference(PositionOf(s.reference, v));
  }
}

}  // namespace

const std::vector<std::shared_ptr<const EnergyTerm>>& EnergyTermList() {
  static const std::vector<std::shared_ptr<const EnergyTerm>> kTerms = {
      std::make_shared<CurvatureTerm>(),
      std::make_shared<MetricEnergyTerm>(),
      std::make_shared<AngleBarrierTerm>(),
      std::make_shared<FoldGuardTerm>(),
      std::make_shared<HingeBarrierTerm>(),
      std::make_shared<DisplacementTerm>()};
  return kTerms;
}

}  // namespace cdsp
