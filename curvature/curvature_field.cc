#include "curvature/curvature_field.h"

#include <Eigen/Geometry>
#include <string>

#include "curvature/curvature_tensor.h"
#include "curvature/errors.h"

namespace cdsp {

CurvatureField ComputeCurvatureField(const Mesh& mesh,
                                     const MeshTopology& topology,
                                     const RegionSet& regions) {
  const int n = mesh.num_vertices();
  CurvatureField field;
  field.radius = regions.radius;
  field.k1.assign(n, 0);
  field.k2.assign(n, 0);
  field.d1.assign(n, Eigen::Vector3d::Zero());
  field.d2.assign(n, Eigen::Vector3d::Zero());
  field.normal.assign(n, Eigen::Vector3d::Zero());
  field.area.assign(n, 0);
  std::vector<const double*> positions;
  for (int v = 0; v < n; ++v) {
    positions.clear();
    for (int k = 0; k < regions.num_dependencies(v); ++k)
      positions.push_back(&mesh.positions[3 * regions.dependencies_of(v)[k]]);
    CurvatureTensor tensor;
    const TensorStatus status =
        EvaluateCurvatureTensor(topology, regions, v, positions.data(), &tensor);
    if (status == TensorStatus::kEmptyRegion) continue;
    if (status != TensorStatus::kOk) {
      throw DegenerateGeometryError(
          v, "the curvature region of vertex " + std::to_string(v) +
                 " holds a zero-area face or a zero-length edge");
    }
    const Eigen::Vector3d face_normal =
        RegionFaceNormal(topology, regions, v, positions.data());
    const PrincipalCurvatures principal = DecomposeCurvatureTensor(tensor.matrix, face_normal);
    // Orient the normal like the region's faces.
    const Eigen::Vector3d normal =
        principal.normal.dot(face_normal) < 0 ? Eigen::Vector3d(-principal.normal) : principal.normal;
    field.k1[v] = principal.k1;
    field.k2[v] = principal.k2;
    field.d1[v] = principal.d1;
    field.d2[v] = normal.cross(principal.d1);
    field.normal[v] = normal;
    field.area[v] = tensor.area;
  }
  return field;
}

}  // namespace cdsp
