#ifndef CDSP_CURVATURE_CURVATURE_EDITS_H_
#define CDSP_CURVATURE_CURVATURE_EDITS_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cdsp/core/enum_names.h"
#include "cdsp/core/mesh.h"
#include "cdsp/core/vertex_selection.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {

/// Target principal curvatures κ̂1, κ̂2 at one scale: what the
/// reconstruction should achieve. `mask` says per vertex which targets
/// are set (kTargetK1 | kTargetK2); a vertex with mask 0 has no curvature
/// term at this scale.
struct TargetField {
  double radius = 0;  ///< the scale (region radius) the targets are for
  std::vector<double> k1;
  std::vector<double> k2;
  std::vector<std::uint8_t> mask;

  int size() const { return static_cast<int>(k1.size()); }
};

inline constexpr std::uint8_t kTargetK1 = 1;
inline constexpr std::uint8_t kTargetK2 = 2;

/// Several target fields at once, one per scale (paper §5, multi-scale
/// editing): the curvature energy sums over all of them.
using MultiScaleTargets = std::vector<TargetField>;

/// Targets equal to `field` (the current curvatures), at its scale. Every
/// vertex with a region gets both targets, or only those in `selection`
/// when given (one flag per vertex).
TargetField TargetsFromField(const CurvatureField& field,
                             const std::vector<bool>* selection = nullptr);

/// The mesh's own curvatures at region radius `radius` (0: the smallest
/// scale) as targets: the usual start of an edit.
TargetField MeshCurvatureTargets(const Mesh& mesh, double radius = 0);

/// Which principal curvature an edit changes.
enum class Which { kK1, kK2, kBoth };
template <>
struct EnumNames<Which> {
  static constexpr std::pair<Which, const char*> kTable[] = {
      {Which::kK1, "k1"}, {Which::kK2, "k2"}, {Which::kBoth, "both"}};
};

/// Where and on what an edit acts: `which` curvature, at the vertices
/// flagged in `selection` (all when null). Every other target keeps its
/// current value.
struct EditScope {
  Which which = Which::kBoth;
  const std::vector<bool>* selection = nullptr;
};

/// `selection`, unless it selects no vertex: a region that holds nothing is
/// a mistake, not an edit of nothing. Throws InvalidInputError "WHAT
/// contains no vertex of the mesh".
std::vector<bool> RequireSomeVertex(std::vector<bool> selection,
                                    const std::string& what);

// The edits. Each changes `targets` in place and afterwards keeps κ̂1 ≥ κ̂2
// where both are set (swapping the pair where an edit crossed them: the
// surface's κ1 is its larger curvature by definition).

/// κ̂ → change(κ̂) at every target the scope selects: how an edit that
/// acts on each value alone is written (the edit table's entries can use it
/// directly).
void MapCurvature(TargetField& targets,
                  const std::function<double(double)>& change,
                  const EditScope& scope = {});
/// κ̂ → a κ̂.
void ScaleCurvature(TargetField& targets, double factor,
                    const EditScope& scope = {});
/// κ̂ → c.
void SetCurvature(TargetField& targets, double value,
                  const EditScope& scope = {});
/// κ̂ → −κ̂.
void NegateCurvature(TargetField& targets, const EditScope& scope = {});
/// κ̂ → min(max(κ̂, low), high); pass ±infinity for a one-sided clamp.
/// Throws InvalidInputError when low > high.
void ClampCurvature(TargetField& targets, double low, double high,
                    const EditScope& scope = {});
/// Feature enhancement (paper §5): of κ̂1, κ̂2, the one of larger magnitude,
/// κ_a, moves away from zero by λ (|κ_a| − |κ_b|). `scope.which` is ignored.
void EnhanceFeatures(TargetField& targets, double lambda,
                     const EditScope& scope = {});
/// Cross-scale: the targets become the curvatures of `coarse`, a field
/// measured at a larger scale (the paper uses 4 × the one-ring radius).
void SetFromField(TargetField& targets, const CurvatureField& coarse,
                  const EditScope& scope = {});

/// The median of |H| = |κ̂1 + κ̂2| / 2 over the vertices with both targets
/// set (0 if none): the bilateral filters' default range width.
double MedianAbsMeanCurvature(const TargetField& targets);

/// The bilateral filter of curvatures (paper Eq. 15, with κ_j in the
/// numerator where the paper misprints κ_i):
///   κ̂_i = Σ_j φc(|v_i − v_j|) φs(|κ_i − κ_j|) κ_j / Σ_j φc(…) φs(…),
/// j over `neighbourhoods` (BuildRegions members: vertices reachable within
/// its radius), φc and φs Gaussians of widths `spatial_sigma` and
/// `range_sigma`, applied to κ1 and κ2 separately, `iterations` times.
struct BilateralOptions {
  /// 0: half the neighbourhoods' radius (they reach 2 σ, where φc has
  /// fallen to e⁻²).
  double spatial_sigma = 0;
  /// 0: the median of |H| = |κ̂1 + κ̂2| / 2 over the targets set.
  double range_sigma = 0;
  int iterations = 1;
};
/// Throws InvalidInputError for a negative, NaN or infinite width, a zero
/// spatial width with neighbourhoods of radius 0, or neighbourhoods of
/// another mesh.
void BilateralFilter(TargetField& targets, const Mesh& mesh,
                     const RegionSet& neighbourhoods,
                     const BilateralOptions& options = {},
                     const EditScope& scope = {});

/// The bilateral filter of the curvature tensors: Eq. 15's weights, its
/// range term taken for κ1 and κ2 together (φs(|Δκ1|) φs(|Δκ2|)), average
/// the tensors κ̂1 d1 d1ᵀ + κ̂2 d2 d2ᵀ of the neighbours (d1, d2 from
/// `frames`, the field the targets were read from), and the new κ̂1 ≥ κ̂2
/// are the averaged tensor's eigenvalues in the plane of the vertex's own
/// d1, d2. Filtering κ1 and κ2 one by one keeps the bias noise gives them:
/// any disturbance widens κ1 − κ2, so κ1 rises and κ2 falls on average. The
/// tensor is linear in the disturbance, and its average is not biased.
/// Only vertices with both targets set take part; `scope.which` says which
/// of the two each selected vertex takes from the average. Throws as
/// BilateralFilter does, and for frames of another mesh.
void TensorBilateralFilter(TargetField& targets, const CurvatureField& frames,
                           const Mesh& mesh, const RegionSet& neighbourhoods,
                           const BilateralOptions& options = {},
                           const EditScope& scope = {});

/// Plain Laplacian smoothing of curvatures, the bilateral filter's
/// baseline: each step replaces κ̂_i by the mean over its one-ring
/// neighbours, `iterations` times.
void LaplacianSmoothing(TargetField& targets, const MeshTopology& topology,
                        int iterations, const EditScope& scope = {});

}  // namespace cdsp

#endif  // CDSP_CURVATURE_CURVATURE_EDITS_H_
