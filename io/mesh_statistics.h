#ifndef CDSP_IO_MESH_STATISTICS_H_
#define CDSP_IO_MESH_STATISTICS_H_

#include <Eigen/Core>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// What a user wants to know about a mesh before editing it.
struct MeshStatistics {
  int vertices = 0;
  int faces = 0;
  int edges = 0;
  int unreferenced_vertices = 0;
  int boundary_edges = 0;
  int boundary_loops = 0;
  int connected_components = 0;  ///< over referenced vertices
  int euler_characteristic = 0;  ///< V − E + F over referenced vertices
  /// Σ genus of the components, from χ = 2c − 2g − b. Meaningful only for
  /// a valid (manifold, oriented) mesh.
  int genus = 0;

  Eigen::Vector3d bounding_box_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounding_box_max = Eigen::Vector3d::Zero();
  double bounding_box_diagonal = 0;

  double edge_length_min = 0;
  double edge_length_mean = 0;
  double edge_length_max = 0;
  double total_area = 0;
  double face_area_min = 0;
  /// Smallest inner angle, over all faces and as a mean of each face's
  /// smallest, in degrees (60 for equilateral triangles).
  double min_angle_degrees = 0;
  double mean_min_angle_degrees = 0;
  /// Aspect ratio R / (2r) (circumradius over twice the inradius): 1 for an
  /// equilateral triangle, growing without bound for slivers.
  double aspect_ratio_max = 0;
  double aspect_ratio_mean = 0;
};

/// Computes the statistics of `mesh`. Vertex indices must be in range (see
/// ValidateMesh); faces that use a vertex twice are left out of the
/// geometric figures.
MeshStatistics ComputeMeshStatistics(const Mesh& mesh);

}  // namespace cdsp

#endif  // CDSP_IO_MESH_STATISTICS_H_
