#ifndef CDSP_CURVATURE_CURVATURE_TENSOR_H_
#define CDSP_CURVATURE_CURVATURE_TENSOR_H_

#include <Eigen/Core>
#include <vector>

#include "curvature/discrete_geometry.h"
#include "curvature/mesh_topology.h"
#include "curvature/regions.h"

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
  kDegenerateFace,  ///< a face of the region has zero area, or an edge zero length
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
TensorStatus EvaluateCurvatureTensor(const MeshTopology& topology,
                                     const RegionSet& regions, int v,
                                     const double* const* positions,
                                     CurvatureTensor* tensor,
                                     std::vector<Eigen::Matrix3d>* derivative = nullptr);

/// The principal curvatures in a tensor.
///
/// One eigenvalue belongs to the normal and is dropped; κ1 ≥ κ2 are the
/// other two, signed (convex positive with outward normals). In this tensor
/// the eigenvector of κ1's eigenvalue is the direction of *minimal*
/// curvature and the other way round, so `d1` (the direction of κ1) is the
/// eigenvector of κ2's eigenvalue.
struct PrincipalCurvatures {
  double k1 = 0;
  double k2 = 0;
  Eigen::Vector3d d1 = Eigen::Vector3d::Zero();      ///< unit, direction of κ1
  Eigen::Vector3d d2 = Eigen::Vector3d::Zero();      ///< unit, direction of κ2
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, unoriented
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();   ///< ascending
  Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Zero();  ///< columns, unit
  int k1_index = 0;      ///< eigenvalues[k1_index] == k1
  int k2_index = 0;      ///< eigenvalues[k2_index] == k2
  int normal_index = 0;  ///< the dropped eigenvalue
};

/// Decomposes a (symmetric) curvature tensor.
///
/// The paper drops the eigenvalue closest to zero. Where the surface is
/// flat in one direction (a cylinder, a plane) two eigenvalues are near
/// zero: that choice is then a coin toss between the normal and a tangent,
/// and the eigenvectors of the pair are any two orthogonal vectors of their
/// plane. Given `surface_normal` (any vector along the surface normal, such
/// as RegionFaceNormal), cdsp therefore
/// - drops the eigenvalue whose eigenvector is most parallel to it (the
///   paper's choice wherever the paper's is well defined), and
/// - takes d1 and d2 from the tensor restricted to the plane orthogonal to
///   it (d1: the eigenvector of the smaller restricted eigenvalue, by the
///   swap), and `normal` along it.
/// `eigenvalues`, `eigenvectors` and the indices are always the 3 × 3
/// tensor's, as the curvature derivative (Eq. 18) needs. With a zero
/// `surface_normal` the eigenvalue closest to zero is dropped and the
/// directions are the 3 × 3 eigenvectors.
PrincipalCurvatures DecomposeCurvatureTensor(
    const Eigen::Matrix3d& tensor,
    const Eigen::Vector3d& surface_normal = Eigen::Vector3d::Zero());

/// Twice the area-weighted normal of the faces of region `v` (the sum of
/// their cross products), from the same positions as EvaluateCurvatureTensor.
Eigen::Vector3d RegionFaceNormal(const MeshTopology& topology,
                                 const RegionSet& regions, int v,
                                 const double* const* positions);

}  // namespace cdsp

#endif  // CDSP_CURVATURE_CURVATURE_TENSOR_H_
