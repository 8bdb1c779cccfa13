#include "cdsp/residuals/curvature_cost_function.h"

#include <algorithm>
#include <cmath>

#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_tensor.h"

namespace cdsp {
namespace {

int CountTargets(std::uint8_t mask) {
  return ((mask & kTargetK1) ? 1 : 0) + ((mask & kTargetK2) ? 1 : 0);
}

// Central differences over the analytic term's residuals.
struct CurvatureResidual {
  explicit CurvatureResidual(std::shared_ptr<const CurvatureCostFunction> cost)
      : cost(std::move(cost)) {}
  bool operator()(double const* const* parameters, double* residuals) const {
    return cost->Evaluate(parameters, residuals, nullptr);
  }
  std::shared_ptr<const CurvatureCostFunction> cost;
};

}  // namespace

CurvatureCostFunction::CurvatureCostFunction(
    std::shared_ptr<const MeshTopology> topology,
    std::shared_ptr<const RegionSet> regions, int vertex, double target_k1,
    double target_k2, std::uint8_t mask, double weight, PrincipalRule rule)
    : topology_(std::move(topology)),
      regions_(std::move(regions)),
      vertex_(vertex),
      target_k1_(target_k1),
      target_k2_(target_k2),
      mask_(mask & (kTargetK1 | kTargetK2)),
      weight_(weight),
      rule_(rule),
      vertices_(regions_->dependencies_of(vertex),
                regions_->dependencies_of(vertex) +
                    regions_->num_dependencies(vertex)) {
  set_num_residuals(CountTargets(mask_));
  for (std::size_t k = 0; k < vertices_.size(); ++k)
    mutable_parameter_block_sizes()->push_back(3);
}

bool CurvatureCostFunction::Evaluate(double const* const* parameters,
                                     double* residuals,
                                     double** jacobians) const {
  CurvatureTensor tensor;
  TensorDerivativeParts parts;
  if (EvaluateCurvatureTensor(
          *topology_, *regions_, vertex_, parameters, &tensor,
          jacobians != nullptr ? &parts : nullptr) != TensorStatus::kOk)
    return false;
  const Eigen::Vector3d face_normal =
      RegionFaceNormal(*topology_, *regions_, vertex_, parameters);
  const PrincipalCurvatures principal =
      DecomposeCurvatureTensor(tensor.matrix, face_normal, rule_);
  if (!std::isfinite(principal.k1) || !std::isfinite(principal.k2))
    return false;
  int row = 0;
  if (mask_ & kTargetK1)
    residuals[row++] = weight_ * (target_k1_ - principal.k1);
  if (mask_ & kTargetK2)
    residuals[row++] = weight_ * (target_k2_ - principal.k2);
  if (jacobians == nullptr) return true;

  // ∂(uᵀ K u) along κ1's and κ2's eigenvectors, and for the rules on K's
  // eigenvalues along the third one too (the three sum to ∂ trace K).
  const bool tangent_plane = rule_ == PrincipalRule::kTangentPlane;
  const Eigen::Vector3d directions[3] = {principal.u1, principal.u2,
                                         principal.u1.cross(principal.u2)};
  const int count = tangent_plane ? 2 : 3;
  std::vector<Eigen::Vector3d> gradient;
  DirectionalTensorDerivative(parts, tensor, directions, count, &gradient);
  const std::vector<Eigen::Vector2d> dk =
      tangent_plane ? TangentPlaneDerivative(parameters, tensor.matrix,
                                             gradient, face_normal, principal)
                    : EigenvalueDerivative(gradient, principal);
  for (std::size_t k = 0; k < vertices_.size(); ++k) {
    if (jacobians[k] == nullptr) continue;
    for (int c = 0; c < 3; ++c) {
      int r = 0;
      if (mask_ & kTargetK1)
        jacobians[k][3 * r++ + c] = -weight_ * dk[3 * k + c][0];
      if (mask_ & kTargetK2)
        jacobians[k][3 * r++ + c] = -weight_ * dk[3 * k + c][1];
    }
  }
  return true;
}

// κ = uᵀ K u over unit u in the plane orthogonal to n = N/|N|, so
//   ∂κ = uᵀ (∂K) u − 2 (nᵀ K u)(u · ∂N)/|N|:
// the second part is the tangent plane turning with the face normal.
std::vector<Eigen::Vector2d> CurvatureCostFunction::TangentPlaneDerivative(
    double const* const* parameters, const Eigen::Matrix3d& tensor,
    const std::vector<Eigen::Vector3d>& gradient,
    const Eigen::Vector3d& face_normal,
    const PrincipalCurvatures& principal) const {
  const Eigen::Vector3d n = face_normal.normalized();
  const Eigen::Vector3d u[2] = {principal.u1, principal.u2};
  std::vector<Eigen::Vector3d> edges;
  RegionFaceNormalDerivative(*topology_, *regions_, vertex_, parameters,
                             &edges);
  double coefficient[2];
  for (int i = 0; i < 2; ++i)
    coefficient[i] = -2 * n.dot(tensor * u[i]) / face_normal.norm();
  const double scale = std::max(std::abs(principal.k1), std::abs(principal.k2));
  const bool umbilic =
      principal.k1 - principal.k2 <= kEigenvalueMeetTolerance * scale;
  std::vector<Eigen::Vector2d> dk(3 * edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Eigen::Vector3d turn[2] = {coefficient[0] * edges[k].cross(u[0]),
                                     coefficient[1] * edges[k].cross(u[1])};
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector2d& d = dk[3 * k + c];
      for (int i = 0; i < 2; ++i) d[i] = gradient[2 * k + i][c] + turn[i][c];
      if (umbilic) d.setConstant(d.mean());  // Eq. 20
    }
  }
  return dk;
}

// Eq. 18–20 on K's own eigenvalues.
std::vector<Eigen::Vector2d> CurvatureCostFunction::EigenvalueDerivative(
    const std::vector<Eigen::Vector3d>& gradient,
    const PrincipalCurvatures& principal) const {
  const Eigen::Vector3d& lambda = principal.eigenvalues;
  const double scale = lambda.cwiseAbs().maxCoeff();
  auto meet = [&](int a, int b) {
    return std::abs(lambda[a] - lambda[b]) <= kEigenvalueMeetTolerance * scale;
  };
  const bool umbilic = meet(principal.k1_index, principal.k2_index);
  const bool k1_meets_normal =
      !umbilic && meet(principal.k1_index, principal.normal_index);
  const bool k2_meets_normal =
      !umbilic && meet(principal.k2_index, principal.normal_index);
  std::vector<Eigen::Vector2d> dk(gradient.size());
  for (std::size_t k = 0; 3 * k < gradient.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      double dk1 = gradient[3 * k][c];
      double dk2 = gradient[3 * k + 1][c];
      const double dH =
          0.5 * (dk1 + dk2 + gradient[3 * k + 2][c]);  // Eq. 19: ½ ∂ trace K
      if (umbilic) {                                   // Eq. 20
        dk1 = dk2 = dH;
      } else if (k2_meets_normal) {  // cylindric: κ2 from H
        dk2 = 2 * dH - dk1;
      } else if (k1_meets_normal) {  // cylindric: κ1 from H
        dk1 = 2 * dH - dk2;
      }
      dk[3 * k + c] = Eigen::Vector2d(dk1, dk2);
    }
  }
  return dk;
}

std::unique_ptr<ceres::CostFunction> NumericCurvatureCostFunction(
    std::shared_ptr<const MeshTopology> topology,
    std::shared_ptr<const RegionSet> regions, int vertex, double target_k1,
    double target_k2, std::uint8_t mask, double weight, PrincipalRule rule) {
  return NumericTwinOf(std::make_shared<const CurvatureCostFunction>(
      std::move(topology), std::move(regions), vertex, target_k1, target_k2,
      mask, weight, rule));
}

std::unique_ptr<ceres::CostFunction> NumericTwinOf(
    std::shared_ptr<const CurvatureCostFunction> analytic) {
  auto numeric = std::make_unique<
      ceres::DynamicNumericDiffCostFunction<CurvatureResidual, ceres::CENTRAL>>(
      new CurvatureResidual(analytic));
  for (std::size_t k = 0; k < analytic->vertices().size(); ++k)
    numeric->AddParameterBlock(3);
  numeric->SetNumResiduals(analytic->num_residuals());
  return numeric;
}

std::vector<double*> CurvatureParameterBlocks(const RegionSet& regions,
                                              int vertex, double* positions) {
  std::vector<double*> blocks;
  for (int k = 0; k < regions.num_dependencies(vertex); ++k)
    blocks.push_back(positions + 3 * regions.dependencies_of(vertex)[k]);
  return blocks;
}

}  // namespace cdsp
