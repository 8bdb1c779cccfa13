#ifndef CDSP_CURVATURE_CURVATURE_FIELD_H_
#define CDSP_CURVATURE_CURVATURE_FIELD_H_

#include <Eigen/Core>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {

/// Principal curvatures of every vertex at one scale.
///
/// Vertices without faces (unreferenced) have κ = 0, zero vectors and area
/// 0. Directions and normals are oriented for output: `normal` agrees with
/// the region's area-weighted face normal (outward for an outward-oriented
/// mesh) and (d1, d2, normal) is right-handed.
struct CurvatureField {
  double radius = 0;       ///< the scale's radius (0: smallest)
  std::vector<double> k1;  ///< κ1 ≥ κ2, signed, convex positive
  std::vector<double> k2;
  std::vector<Eigen::Vector3d> d1;      ///< unit direction of κ1
  std::vector<Eigen::Vector3d> d2;      ///< unit direction of κ2
  std::vector<Eigen::Vector3d> normal;  ///< unit
  std::vector<double> area;             ///< |B(v)|

  int size() const { return static_cast<int>(k1.size()); }
  /// H = (κ1 + κ2) / 2.
  double mean(int v) const { return 0.5 * (k1[v] + k2[v]); }
  /// K = κ1 κ2.
  double gaussian(int v) const { return k1[v] * k2[v]; }
};

/// Curvatures of `mesh` (its current positions) over `regions`. Throws
/// DegenerateGeometryError naming the first vertex whose region holds a
/// zero-area face or zero-length edge. `rule` reads κ1, κ2 from each
/// region's tensor (DecomposeCurvatureTensor, with the region's face normal).
CurvatureField ComputeCurvatureField(
    const Mesh& mesh, const MeshTopology& topology, const RegionSet& regions,
    PrincipalRule rule = PrincipalRule::kTangentPlane);

/// H = (κ1 + κ2) / 2 at every vertex, of a field's or targets' curvatures.
std::vector<double> MeanCurvatures(const std::vector<double>& k1,
                                   const std::vector<double>& k2);

}  // namespace cdsp

#endif  // CDSP_CURVATURE_CURVATURE_FIELD_H_
