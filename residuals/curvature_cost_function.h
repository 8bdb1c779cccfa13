#ifndef CDSP_RESIDUALS_CURVATURE_COST_FUNCTION_H_
#define CDSP_RESIDUALS_CURVATURE_COST_FUNCTION_H_

#include <ceres/ceres.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {

/// The curvature term of one vertex at one scale (paper Eq. 5):
///
///   r1 = w (κ̂1 − κ'1),   r2 = w (κ̂2 − κ'2),   w = sqrt(k_c A_i),
///
/// κ' the principal curvatures of the current positions (the curvature
/// module's tensor over the vertex's region, read by `DecomposeCurvatureTensor`
/// with `rule`).
/// Only the targets in `mask` (kTargetK1, kTargetK2) are residuals, in that
/// order: one or two.
///
/// Parameter blocks: the positions (x, y, z) of every vertex that moves
/// K(v), in the order of `vertices()` (the region's dependencies; at the
/// smallest scale the closed one-ring). Jacobian of block k: row-major
/// num_residuals × 3, ∂r/∂x_k = −w ∂κ'/∂x_k. By the tangent-plane rule
/// (the default) κ' = uᵀ K u for the unit eigenvector u of K restricted to
/// the plane orthogonal to n = N/|N| (N the region's face normal), so
///
///   ∂κ' = uᵀ (∂K) u − 2 (nᵀ K u)(u · ∂N) / |N|,
///
/// the second part being the plane turning with the faces. By the rules
/// that drop an eigenvalue of K, ∂κ' follows the paper's Eq. 18–20:
///
/// - distinct eigenvalues: ∂λ = uᵀ (∂K) u for the eigenvalue's unit
///   eigenvector u (Eq. 18);
/// - a cylindric point (one principal curvature's eigenvalue meets the
///   normal's): the other curvature by Eq. 18, this one from the mean
///   curvature, ∂κ = 2 ∂H − ∂κ_other with H = ½ trace K (Eq. 19);
/// - an umbilic (κ1 meets κ2): ∂κ1 = ∂κ2 = ∂H (Eq. 20), the average of the
///   derivatives that meet there (Kim, Choi and Ha 2002); the tangent-plane
///   rule averages the same way.
///
/// Two eigenvalues meet when they differ by at most
/// kEigenvalueMeetTolerance times the largest eigenvalue magnitude.
///
/// `Evaluate` returns false (and never NaN) where the region is degenerate
/// (zero-area face, zero-length edge). The topology and regions are shared
/// by all vertices' terms and must stay unchanged while the cost function
/// lives.
class CurvatureCostFunction : public ceres::CostFunction {
 public:
  CurvatureCostFunction(std::shared_ptr<const MeshTopology> topology,
                        std::shared_ptr<const RegionSet> regions, int vertex,
                        double target_k1, double target_k2, std::uint8_t mask,
                        double weight,
                        PrincipalRule rule = PrincipalRule::kTangentPlane);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// The vertices whose positions are the parameter blocks, in order.
  const std::vector<int>& vertices() const { return vertices_; }
  int vertex() const { return vertex_; }

  /// Reweights the term (the metric evolution's reset: w follows the
  /// reference's area).
  void SetWeight(double weight) { weight_ = weight; }
  double weight() const { return weight_; }

  /// Below this relative gap, two eigenvalues of K are treated as equal.
  /// Eq. 18 needs the eigenvalue's own eigenvector; for a pair closer than
  /// 1e-6 of the tensor's scale that eigenvector is set by which way the
  /// pair splits under the next step rather than by the surface, and κ has
  /// a kink there, so the averaged derivative serves Levenberg–Marquardt
  /// better. Above it, floating-point eigenvectors are accurate to about
  /// 1e-10 and Eq. 18 is exact.
  static constexpr double kEigenvalueMeetTolerance = 1e-6;

 private:
  // ∂(κ1, κ2) per dependency and coordinate (index 3k + c), by each rule,
  // from DirectionalTensorDerivative along (u1, u2) and (u1, u2, u1 × u2).
  std::vector<Eigen::Vector2d> TangentPlaneDerivative(
      double const* const* parameters, const Eigen::Matrix3d& tensor,
      const std::vector<Eigen::Vector3d>& gradient,
      const Eigen::Vector3d& face_normal,
      const PrincipalCurvatures& principal) const;
  std::vector<Eigen::Vector2d> EigenvalueDerivative(
      const std::vector<Eigen::Vector3d>& gradient,
      const PrincipalCurvatures& principal) const;

  std::shared_ptr<const MeshTopology> topology_;
  std::shared_ptr<const RegionSet> regions_;
  int vertex_;
  double target_k1_;
  double target_k2_;
  std::uint8_t mask_;
  double weight_;
  PrincipalRule rule_;
  std::vector<int> vertices_;
};

/// The same residual differentiated numerically (Ceres' central
/// differences over CurvatureCostFunction::Evaluate without Jacobians): for
/// tests and for the analytic-versus-numeric comparison.
std::unique_ptr<ceres::CostFunction> NumericCurvatureCostFunction(
    std::shared_ptr<const MeshTopology> topology,
    std::shared_ptr<const RegionSet> regions, int vertex, double target_k1,
    double target_k2, std::uint8_t mask, double weight,
    PrincipalRule rule = PrincipalRule::kTangentPlane);
/// The numeric twin of `analytic` itself: it follows its SetWeight.
std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const CurvatureCostFunction> analytic);

/// The parameter blocks of a curvature term in a flat position buffer
/// (3 doubles per vertex): pass them to ceres::Problem::AddResidualBlock.
std::vector<double*> CurvatureParameterBlocks(const RegionSet& regions,
                                              int vertex, double* positions);

}  // namespace cdsp

#endif  // CDSP_RESIDUALS_CURVATURE_COST_FUNCTION_H_
