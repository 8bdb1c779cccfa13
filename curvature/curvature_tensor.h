#ifndef CDSP_CURVATURE_CURVATURE_TENSOR_H_
#define CDSP_CURVATURE_CURVATURE_TENSOR_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/enum_names.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {

/// The Cohen-Steiner–Morvan curvature tensor of one region (paper Eq. 4):
///   K(v) = (1/|B|) Σ_{e ∈ B} β(e) |e ∩ B| ē ēᵀ,
/// with β the signed dihedral angle (DihedralAngle), |e ∩ B| the edge's
/// length times its fraction inside B, ē its unit direction, and |B| the
/// region's area, Σ_f B_f A_f.
struct CurvatureTensor {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();
  double area = 0;  ///< |B|
};

/// One edge's term of Eq. 4 before its fraction inside B: β(e) |e| ē ēᵀ.
/// Returns false when a face of the hinge has zero area or the edge zero
/// length.
bool EdgeTensorTerm(const Hinge& hinge, Eigen::Matrix3d* term);

/// Why a tensor could not be evaluated.
enum class TensorStatus {
  kOk,
  kEmptyRegion,     ///< the vertex has no faces
  kDegenerateFace,  ///< a face of the region has zero area, or an edge zero
                    ///< length
};

/// Evaluates K(v) for region `v` of `regions`. `positions[k]` points to the
/// x, y, z of the region's k-th dependency (regions.dependencies_of(v)[k]),
/// the layout of a Ceres parameter-block array.
///
/// With `derivative`, it also computes ∂K/∂x for every dependency (paper
/// Eq. 21–27): derivative[3k + c] = ∂K / ∂(x_k)_c, c ∈ {x, y, z}; the
/// vector is resized to 3 × num_dependencies.
///
/// On any status but kOk the outputs are unspecified; nothing is NaN when
/// the status is kOk.
TensorStatus EvaluateCurvatureTensor(
    const MeshTopology& topology, const RegionSet& regions, int v,
    const double* const* positions, CurvatureTensor* tensor,
    std::vector<Eigen::Matrix3d>* derivative = nullptr);

/// What ∂K is made of, gathered by one pass over the region: per edge its
/// hinge's dependency slots (p, q, r, s as in Hinge), its fraction inside
/// B, β and ∇β, and e = q − p; per dependency ∂|B|.
struct TensorDerivativeParts {
  struct Edge {
    std::array<int, 4> slots;
    double fraction;
    double beta;
    Eigen::Vector3d e;
    std::array<Eigen::Vector3d, 4> beta_gradient;
  };
  std::vector<Edge> edges;
  std::vector<Eigen::Vector3d> area_gradient;
};

/// K(v) as above (the same K to the bit) and, in `parts`, what its
/// derivative needs: pass them to DirectionalTensorDerivative once the
/// directions are known, so that β is computed once per edge.
TensorStatus EvaluateCurvatureTensor(const MeshTopology& topology,
                                     const RegionSet& regions, int v,
                                     const double* const* positions,
                                     CurvatureTensor* tensor,
                                     TensorDerivativeParts* parts);

/// The gradients of uᵀ K u for `count` fixed directions u, without forming
/// ∂K: all that the principal curvatures' derivatives need (Eq. 18:
/// ∂λ = uᵀ (∂K) u for λ's unit eigenvector u), for a fraction of the work
/// of the full `derivative`. `parts` and `tensor` come from one
/// EvaluateCurvatureTensor call. gradient[count·k + i] = ∂(u_iᵀ K u_i)/∂x_k
/// for the region's k-th dependency; the vector is resized to
/// count × num_dependencies. With orthonormal u_0, u_1, u_2 the three
/// gradients sum to ∂ trace K.
void DirectionalTensorDerivative(const TensorDerivativeParts& parts,
                                 const CurvatureTensor& tensor,
                                 const Eigen::Vector3d* directions, int count,
                                 std::vector<Eigen::Vector3d>* gradient);

/// How the principal curvatures are read from a curvature tensor K.
///
/// K has three eigenvalues; one belongs to the normal and two to the
/// tangent plane. The rules differ in how the normal's part is set apart.
enum class PrincipalRule {
  /// κ1, κ2 are the eigenvalues of K restricted to the plane orthogonal to
  /// the region's face normal, (P K P with P = I − n nᵀ). A continuous
  /// function of the positions everywhere, and the default.
  kTangentPlane,
  /// Drop the eigenvalue of K whose eigenvector is most parallel to the
  /// face normal; κ1, κ2 are the other two. Jumps where two eigenvectors
  /// swap which one is closer to the normal.
  kNormalEigenvector,
  /// The paper's rule: drop the eigenvalue of K closest to zero. A coin
  /// toss where the surface is flat in one direction (cylinder, plane).
  kSmallestEigenvalue,
};

template <>
struct EnumNames<PrincipalRule> {
  static constexpr std::pair<PrincipalRule, const char*> kTable[] = {
      {PrincipalRule::kTangentPlane, "tangent_plane"},
      {PrincipalRule::kNormalEigenvector, "normal_eigenvector"},
      {PrincipalRule::kSmallestEigenvalue, "smallest_eigenvalue"}};
};

/// The rules in one sentence, for every front end's option help.
inline constexpr char kPrincipalRuleHelp[] =
    "How the principal curvatures are read from the tensor: tangent_plane "
    "(continuous), normal_eigenvector or smallest_eigenvalue (the paper's).";

/// The principal curvatures in a tensor.
///
/// κ1 ≥ κ2, signed (convex positive with outward normals). In this tensor
/// the eigenvector of κ1's eigenvalue is the direction of *minimal*
/// curvature and the other way round, so `d1` (the direction of κ1) is the
/// eigenvector of κ2's eigenvalue.
struct PrincipalCurvatures {
  double k1 = 0;
  double k2 = 0;
  Eigen::Vector3d d1 = Eigen::Vector3d::Zero();      ///< unit, direction of κ1
  Eigen::Vector3d d2 = Eigen::Vector3d::Zero();      ///< unit, direction of κ2
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, unoriented
  /// Unit eigenvectors of κ1's and κ2's eigenvalues (u1 = d2, u2 = d1 under
  /// the swap): of the restricted tensor for kTangentPlane, of K otherwise.
  Eigen::Vector3d u1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d u2 = Eigen::Vector3d::Zero();
  /// For the rules that drop an eigenvalue of K: K's eigenvalues
  /// (ascending) and the indices of κ1, κ2 and the dropped one, as the
  /// derivative's cases (Eq. 18–20) need. Unset for kTangentPlane.
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  int k1_index = 0;      ///< eigenvalues[k1_index] == k1
  int k2_index = 0;      ///< eigenvalues[k2_index] == k2
  int normal_index = 0;  ///< the dropped eigenvalue
};

/// Decomposes a (symmetric) curvature tensor by `rule`. `surface_normal`
/// is any nonzero vector along the surface normal (RegionFaceNormal): the
/// tangent-plane rule projects on its plane and the normal-eigenvector rule
/// compares with it; `normal` is along it for both. The directions d1, d2
/// always come from the tensor restricted to that plane (d1: the
/// eigenvector of the smaller restricted eigenvalue, by the swap), so they
/// are well defined where eigenvalues of K coincide. With a zero
/// `surface_normal`, or by kSmallestEigenvalue with a zero one, the
/// eigenvalue closest to zero is dropped and the directions and the normal
/// are K's eigenvectors.
PrincipalCurvatures DecomposeCurvatureTensor(
    const Eigen::Matrix3d& tensor,
    const Eigen::Vector3d& surface_normal = Eigen::Vector3d::Zero(),
    PrincipalRule rule = PrincipalRule::kTangentPlane);

/// Twice the area-weighted normal of the faces of region `v` (the sum of
/// their cross products), from the same positions as EvaluateCurvatureTensor.
Eigen::Vector3d RegionFaceNormal(const MeshTopology& topology,
                                 const RegionSet& regions, int v,
                                 const double* const* positions);

/// The derivative of N = RegionFaceNormal as one vector per dependency:
/// moving the region's k-th dependency by δ changes N by δ × edges[k] (so
/// ∂(u · N)/∂x_k = edges[k] × u for any fixed u). `edges` is resized to
/// num_dependencies. What the tangent-plane rule's derivative needs.
void RegionFaceNormalDerivative(const MeshTopology& topology,
                                const RegionSet& regions, int v,
                                const double* const* positions,
                                std::vector<Eigen::Vector3d>* edges);

}  // namespace cdsp

#endif  // CDSP_CURVATURE_CURVATURE_TENSOR_H_
