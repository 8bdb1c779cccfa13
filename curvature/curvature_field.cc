#include "cdsp/curvature/curvature_field.h"

#include <Eigen/Geometry>
#include <string>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/errors.h"
#include "cdsp/curvature/curvature_tensor.h"

namespace cdsp {

CurvatureField ComputeCurvatureField(const Mesh& mesh,
                                     const MeshTopology& topology,
                                     const RegionSet& regions,
                                     PrincipalRule rule) {
  const int n = mesh.num_vertices();
  CurvatureField field;
  field.radius = regions.radius;
  field.k1.assign(n, 0);
  field.k2.assign(n, 0);
  field.d1.assign(n, Eigen::Vector3d::Zero());
  field.d2.assign(n, Eigen::Vector3d::Zero());
  field.normal.assign(n, Eigen::Vector3d::Zero());
  field.area.assign(n, 0);

  // Every edge and face term once (regions overlap), then sums per region:
  // K(v) = Σ_e (hits/2) β|e|ēēᵀ / Σ_f (hits/3) A_f, as EvaluateCurvatureTensor.
  std::vector<Eigen::Matrix3d> edge_terms(topology.num_edges());
  std::vector<char> edge_ok(topology.num_edges(), 0);
  for (int e = 0; e < topology.num_edges(); ++e) {
    const TopologyEdge& edge = topology.edges[e];
    if (edge.is_boundary()) continue;
    const Hinge hinge{mesh.vertex(edge.from), mesh.vertex(edge.to),
                      mesh.vertex(edge.opposite0), mesh.vertex(edge.opposite1)};
    edge_ok[e] = EdgeTensorTerm(hinge, &edge_terms[e]);
  }
  std::vector<Eigen::Vector3d> face_normals(
      topology.faces.size());  // |N_f| = 2 A_f
  for (std::size_t f = 0; f < topology.faces.size(); ++f) {
    const auto& t = topology.faces[f];
    face_normals[f] = (mesh.vertex(t[1]) - mesh.vertex(t[0]))
                          .cross(mesh.vertex(t[2]) - mesh.vertex(t[0]));
  }

  for (int v = 0; v < n; ++v) {
    if (regions.face_offsets[v] == regions.face_offsets[v + 1])
      continue;  // no faces
    auto degenerate = [&] {
      return DegenerateGeometryError(
          v, "the curvature region of vertex " + std::to_string(v) +
                 " holds a zero-area face or a zero-length edge");
    };
    double area = 0;
    Eigen::Vector3d face_normal = Eigen::Vector3d::Zero();
    for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1];
         ++k) {
      const RegionElement& element = regions.faces[k];
      const double face_area = 0.5 * face_normals[element.index()].norm();
      if (!(face_area > 0)) throw degenerate();
      area += element.hits() / 3.0 * face_area;
      face_normal += face_normals[element.index()];
    }
    Eigen::Matrix3d weighted = Eigen::Matrix3d::Zero();
    for (int k = regions.edge_offsets[v]; k < regions.edge_offsets[v + 1];
         ++k) {
      const RegionElement& element = regions.edges[k];
      if (!edge_ok[element.index()]) throw degenerate();
      weighted += element.hits() / 2.0 * edge_terms[element.index()];
    }
    const PrincipalCurvatures principal =
        DecomposeCurvatureTensor(weighted / area, face_normal, rule);
    // Orient the normal like the region's faces.
    const Eigen::Vector3d normal = principal.normal.dot(face_normal) < 0
                                       ? Eigen::Vector3d(-principal.normal)
                                       : principal.normal;
    field.k1[v] = principal.k1;
    field.k2[v] = principal.k2;
    field.d1[v] = principal.d1;
    field.d2[v] = normal.cross(principal.d1);
    field.normal[v] = normal;
    field.area[v] = area;
  }
  return field;
}

std::vector<double> MeanCurvatures(const std::vector<double>& k1,
                                   const std::vector<double>& k2) {
  std::vector<double> h(k1.size());
  for (std::size_t v = 0; v < h.size(); ++v) h[v] = 0.5 * (k1[v] + k2[v]);
  return h;
}

}  // namespace cdsp
