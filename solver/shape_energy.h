#ifndef CDSP_SOLVER_SHAPE_ENERGY_H_
#define CDSP_SOLVER_SHAPE_ENERGY_H_

// cdsp's energy for one mesh, to add to any ceres::Problem: the one include
// a program needs to mix cdsp's curvature, metric and displacement terms
// with residuals of its own (examples/embed_in_problem.cc shows how).

#include <ceres/problem.h>

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/curvature/score.h"
#include "cdsp/residuals/fold_guard.h"
#include "cdsp/solver/energy_terms.h"

namespace cdsp {

/// Which metric term keeps the triangles in shape (paper §3.2).
enum class MetricTerm {
  kConformal,  ///< inner angles (Eq. 7): the shape may scale
  kIsometric,  ///< edge lengths (Eq. 6): lengths and areas kept too
};

/// Which areas weigh each vertex's curvature residual (Eq. 5's A_i).
enum class CurvatureAreas {
  /// The input's barycentric cells, all through the metric evolution: the
  /// weights σ (Eq. 16) uses, so the energy measures what σ scores.
  kInput,
  /// The reference's cells, moving on with the shape in every outer
  /// iteration (the paper's evolution). A vertex whose cells grow then
  /// weighs more in the next outer iteration, and a vertex flung out
  /// gains weight while its curvature falls: on meshes with slivers that
  /// feedback grows spikes (docs/solver.md, "Spikes").
  kReference,
};

/// Hand-derived Jacobians (the paper's appendix) or central differences of
/// the same residuals (for checks and comparisons).
enum class JacobianMode { kAnalytic, kNumeric };

template <>
struct EnumNames<MetricTerm> {
  static constexpr std::pair<MetricTerm, const char*> kTable[] = {
      {MetricTerm::kConformal, "conformal"},
      {MetricTerm::kIsometric, "isometric"}};
};
template <>
struct EnumNames<CurvatureAreas> {
  static constexpr std::pair<CurvatureAreas, const char*> kTable[] = {
      {CurvatureAreas::kInput, "input"},
      {CurvatureAreas::kReference, "reference"}};
};
template <>
struct EnumNames<JacobianMode> {
  static constexpr std::pair<JacobianMode, const char*> kTable[] = {
      {JacobianMode::kAnalytic, "analytic"},
      {JacobianMode::kNumeric, "numeric"}};
};

/// The energy's terms and weights. The energy is (paper Eq. 9, with the
/// metric term chosen by `metric`)
///   E = ½ (k_c E_c + k_metric E_metric + k_d E_d),
/// and the weights are made free of the mesh's size and resolution:
///   k_c = curvature_weight,
///   k_metric = metric_weight / S,
///   k_d = displacement_weight / (n S),
/// with S the mesh's total area and n its number of referenced vertices
/// (E_c and E_metric are area integrals, E_d a plain sum over vertices).
/// A fourth term, not the paper's, keeps the triangles in shape: the angle
/// barrier (AngleBarrierCostFunction) with k_b = angle_barrier_weight / F,
/// F the number of faces (its energy is a mean over faces; a sliver's small
/// area must not make it cheap). Scaling a mesh by s scales the solution
/// by s.
struct ShapeEnergyOptions {
  double curvature_weight = 1;
  double metric_weight = 1000;
  double displacement_weight = 1;
  MetricTerm metric = MetricTerm::kConformal;
  CurvatureAreas curvature_areas = CurvatureAreas::kReference;
  JacobianMode jacobian = JacobianMode::kAnalytic;
  /// How κ' (and the original curvatures of σ) are read from the tensor;
  /// compute the targets by the same rule.
  PrincipalRule principal_rule = PrincipalRule::kTangentPlane;
  /// How far the regions of targets at scales above 0 reach (in space or
  /// along the surface); build the targets' regions the same way.
  RegionReach region_reach = RegionReach::kEuclidean;
  /// The angle barrier's weight (0: no barrier) and floor: a corner costs
  /// nothing while its angle stays within [θ, 180° − θ], θ the smaller of
  /// `floor_angle_degrees` and the corner's angle in the mesh (a sliver of
  /// the input may stay one, but is pushed back smoothly when it gets
  /// thinner). Below the sliver angle (kSliverAngleDegrees, or half the
  /// mesh's smallest inner angle where that is thinner) a corner is refused
  /// outright, as the fold guard refuses a fold.
  double angle_barrier_weight = 1000;
  double floor_angle_degrees = 15;
  /// Adds a FoldGuard per face: Ceres then rejects every step that turns a
  /// face's normal more than `fold_angle_degrees` from those of most of its
  /// neighbours (or, where the mesh already has them further apart, more
  /// than 10° further: FoldLimit). A single sharp edge is allowed.
  bool fold_guard = true;
  double fold_angle_degrees = 150;
  /// The hinge barrier's weight (0: none): per interior edge that the
  /// reference has bent within 90° of its fold limit (and with
  /// crease_barrier per judged edge, its limit the lower of the two), a
  /// smooth cost from 30° before the limit on (HingeBarrierCostFunction),
  /// weighted by hinge_barrier_weight / E (E interior edges), so that a
  /// step nears the wall at a rising cost instead of being refused at it.
  double hinge_barrier_weight = 1000;
  /// The crease barrier: every edge the shape sanity judges for new creases
  /// (JudgedForCreases) gets a hinge barrier whose limit is at most the
  /// bend at which it would be one (CreaseLimit: kCreaseGrowthDegrees past
  /// the input's bend, and past kCreaseDegrees), so that no edge folds
  /// into a shard, a facet or a torn rim (docs/solver.md, "Thin parts").
  bool crease_barrier = true;
};

/// A corner thinner than this (or than half the mesh's smallest inner
/// angle, where the input is already thinner) is a sliver: the angle
/// barrier refuses it, and the reconstruction's report counts the faces
/// that have one. One wall for the whole mesh: a wall at half of each
/// corner's own input angle refused most steps on scans with slivers
/// (docs/solver.md).
constexpr double kSliverAngleDegrees = 5;

/// The residual blocks one ShapeEnergy::AddTo call added, term by term
/// (EnergyTermList's order), with what moving them to a new reference
/// takes.
struct EnergyBlocks {
  struct Term {
    const EnergyTerm* term = nullptr;
    std::shared_ptr<TermBlocks> blocks;
  };
  std::vector<Term> terms;
  /// How many evaluations the fold guards have refused so far.
  std::shared_ptr<std::atomic<int>> guard_refusals =
      std::make_shared<std::atomic<int>>(0);

  /// The blocks of the term called `name` (EnergyTerm::name); throws
  /// InvalidInputError for a name no term has.
  const std::vector<ceres::ResidualBlockId>& Of(const std::string& name) const;
  /// The terms that carry energy, by name, in EnergyTermList's order (the
  /// guards' residuals are zero or fail): what reports list.
  std::vector<
      std::pair<const char*, const std::vector<ceres::ResidualBlockId>*>>
  Terms() const;
};

/// cdsp's energy on one mesh: its topology, the regions and original
/// curvatures of each target scale, and the weights. Build it once; add its
/// residuals to as many problems as needed (it is not modified by AddTo or
/// Evaluate, so several threads may share it).
class ShapeEnergy {
 public:
  /// Throws InvalidInputError when `targets` do not fit `mesh` (sizes, a
  /// non-finite target), for negative weights or an empty `targets`, and
  /// DegenerateGeometryError (an InvalidInputError) for a mesh whose
  /// curvatures are undefined.
  ShapeEnergy(const Mesh& mesh, MultiScaleTargets targets,
              const ShapeEnergyOptions& options = {});

  /// Adds the energy's residual blocks to `problem` over `positions`, a
  /// buffer of 3 doubles per vertex of the mesh, owned by the caller, that
  /// must outlive the problem: vertex v's parameter block is positions + 3v.
  /// The metric term keeps `reference`'s angles or lengths, the curvature
  /// and metric terms are weighted by its areas, and the displacement term
  /// pulls each vertex towards its position in `reference` (the mesh
  /// itself, or a later shape during metric evolution; same vertices and
  /// faces). The problem takes ownership of the cost functions (Ceres'
  /// default Problem::Options). Vertices the caller wants fixed are made
  /// constant with problem.SetParameterBlockConstant; unreferenced vertices
  /// get no block.
  ///
  /// With `per_face_guards` false, AddTo adds no FoldGuard even where
  /// options().fold_guard asks for them: the caller guards the problem with
  /// MakeFoldGuard instead. `metric_scale` multiplies the metric term's
  /// weight (the reconstruction's continuation).
  EnergyBlocks AddTo(ceres::Problem& problem, double* positions) const;
  EnergyBlocks AddTo(ceres::Problem& problem, double* positions,
                     const Mesh& reference, bool per_face_guards = true,
                     double metric_scale = 1) const;

  /// The fold guard of every face at once over `positions` (the buffer
  /// AddTo was given), with the same limits as the per-face guards: set it
  /// as the problem's Problem::Options::evaluation_callback, call AddTo
  /// without per-face guards, and add a FoldVerdict on one free vertex. The
  /// Jacobian then has one guard row instead of one per face.
  /// Its refusals go to `refusals` (pass the EnergyBlocks' counter).
  std::unique_ptr<MeshFoldGuard> MakeFoldGuard(
      const double* positions,
      std::shared_ptr<std::atomic<int>> refusals = nullptr) const;

  /// Moves the reference of the terms AddTo added (`blocks`, still in
  /// their problem) to `reference`, as if AddTo had been given it: the
  /// curvature terms' area weights, the metric term's angles or lengths and
  /// weights (times `metric_scale`), the displacement term's positions. The
  /// problem's structure is unchanged, so a solve can go on, or a new one
  /// start, without rebuilding it; call it between solves or from the
  /// problem's evaluation callback. The hinge barriers `blocks` have stay
  /// and take the reference's limits. Returns false, changing nothing, when
  /// `reference` bends an edge towards its limit that has none: then build
  /// a new problem.
  /// `cost_change` (optional) receives how the moved terms' cost (½ Σ of
  /// squared residuals) changed at the reference's own positions: where a
  /// solve moves its reference to its current point, the jump in the
  /// energy it minimizes.
  bool SetReference(const EnergyBlocks& blocks, const Mesh& reference,
                    double metric_scale = 1,
                    double* cost_change = nullptr) const;

  /// σ (Eq. 16) of the shape at `positions` (3 doubles per vertex), per
  /// target scale and overall. Throws DegenerateGeometryError when that
  /// shape's curvatures are undefined (a collapsed face).
  Score Evaluate(const double* positions) const;

  /// The highest σ any shape can reach while the `fixed` vertices (one
  /// flag per vertex) stay where they are: σ of a shape that meets every
  /// target except at vertices whose curvature region holds no free vertex;
  /// their curvature cannot change, so their targets count as not met.
  /// `unreachable` (optional) counts those targets that differ from the
  /// original curvature, over all scales.
  Score BestScore(const std::vector<bool>& fixed,
                  int* unreachable = nullptr) const;

  const Mesh& mesh() const { return mesh_; }
  const MeshTopology& topology() const { return *topology_; }
  const MultiScaleTargets& targets() const { return targets_; }
  const ShapeEnergyOptions& options() const { return options_; }
  /// The mesh's own curvatures at each target scale (σ's originals).
  const std::vector<CurvatureField>& originals() const { return original_; }
  /// The mesh's smallest-scale areas (σ's weights).
  const std::vector<double>& areas() const { return areas_; }
  /// Each face's floor angles (radians), corner by corner, as the angle
  /// barrier uses them.
  const std::vector<std::array<double, 3>>& floor_angles() const {
    return floor_angles_;
  }
  /// Each face's sliver angles (radians), corner by corner.
  const std::vector<std::array<double, 3>>& sliver_angles() const {
    return sliver_angles_;
  }
  /// Each edge's fold limit (radians), as the fold guard uses it; π on the
  /// boundary.
  const std::vector<double>& fold_limits() const { return fold_limits_; }
  /// Each edge's crease limit (radians): the bend at which it would be a
  /// new crease (CreaseLimit), π without options().crease_barrier.
  const std::vector<double>& crease_limits() const { return crease_limits_; }
  /// The vertices that belong to a face.
  const std::vector<bool>& referenced() const { return referenced_; }
  /// Per face, per corner j: the apex of the face across edge (j, j + 1)
  /// (−1 on the boundary) and that edge's fold limit.
  struct FaceHinges {
    std::array<int, 3> apex{-1, -1, -1};
    std::array<double, 3> limit{};
  };
  const std::vector<FaceHinges>& face_hinges() const { return face_hinges_; }
  std::shared_ptr<const MeshTopology> shared_topology() const {
    return topology_;
  }
  /// The regions of each target scale, in the order of targets().
  const std::vector<std::shared_ptr<const RegionSet>>& target_regions() const {
    return regions_;
  }
  /// The energy's terms (EnergyTermList) and each one's weight k.
  const std::vector<std::shared_ptr<const EnergyTerm>>& terms() const {
    return terms_;
  }
  const std::vector<double>& term_weights() const { return term_weights_; }

 private:
  // Throws unless `reference` has the mesh's vertices and faces.
  void CheckReference(const Mesh& reference) const;
  // The constructor's steps: each corner's floor and sliver angle, each
  // edge's fold limit.
  void SetAngleLimits();
  void SetFoldLimits();

  Mesh mesh_;
  MultiScaleTargets targets_;
  ShapeEnergyOptions options_;
  std::shared_ptr<const MeshTopology> topology_;
  std::vector<std::shared_ptr<const RegionSet>> regions_;  ///< per target scale
  std::vector<CurvatureField> original_;                   ///< per target scale
  std::shared_ptr<const RegionSet> cells_;                 ///< radius 0
  std::vector<double> areas_;
  std::vector<bool> referenced_;
  std::vector<std::array<double, 3>> floor_angles_;   ///< per face, radians
  std::vector<std::array<double, 3>> sliver_angles_;  ///< per face, radians
  std::vector<double> fold_limits_;                   ///< per edge, radians
  std::vector<double> crease_limits_;                 ///< per edge, radians
  std::vector<FaceHinges> face_hinges_;
  /// EnergyTermList's terms and their weights k (EnergyTerm::Weight).
  std::vector<std::shared_ptr<const EnergyTerm>> terms_;
  std::vector<double> term_weights_;
};

/// The angle between the normals of an interior edge's two faces, radians
/// (0: flat; π: folded flat onto each other).
double HingeAngle(const Mesh& mesh, const TopologyEdge& edge);

/// The fold guard's limit for an edge whose faces' normals are
/// `input_angle` apart in the mesh: `fold_angle`, or 10° beyond the input's
/// own angle where that is larger, at most 180° (no limit: an edge the
/// input already folds).
double FoldLimit(double input_angle, double fold_angle);

/// The bend at which an edge the input bends by `input_angle` would be a
/// new crease (core/shape_sanity.h), radians, at most π.
double CreaseLimit(double input_angle);

/// Ceres' cost (½ Σ of squared residuals) of `blocks` at the problem's
/// current parameter values; 0 for no blocks, infinity where a block's
/// evaluation fails (a guard's refusal, as Ceres counts it).
double BlocksCost(ceres::Problem& problem,
                  const std::vector<ceres::ResidualBlockId>& blocks);

/// BlocksCost of each of `blocks`' terms (EnergyBlocks::Terms), by name.
std::vector<std::pair<std::string, double>> TermCosts(
    ceres::Problem& problem, const EnergyBlocks& blocks);

}  // namespace cdsp

#endif  // CDSP_SOLVER_SHAPE_ENERGY_H_
