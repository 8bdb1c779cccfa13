#ifndef CDSP_CORE_MESH_H_
#define CDSP_CORE_MESH_H_

#include <Eigen/Core>
#include <array>
#include <vector>

namespace cdsp {

/// A triangle mesh on flat arrays, the one mesh type of the library.
///
/// `positions` holds x, y, z of vertex i at 3i, 3i+1, 3i+2. `faces` holds
/// vertex indices, counter-clockwise when seen from outside (so that normals
/// point outward). Vertices that no face references are allowed; every
/// algorithm leaves them where they are.
struct Mesh {
  std::vector<double> positions;
  std::vector<std::array<int, 3>> faces;

  int num_vertices() const { return static_cast<int>(positions.size() / 3); }
  int num_faces() const { return static_cast<int>(faces.size()); }

  /// Position of vertex `i` as an Eigen view into `positions`.
  Eigen::Map<const Eigen::Vector3d> vertex(int i) const {
    return Eigen::Map<const Eigen::Vector3d>(positions.data() + 3 * i);
  }
  Eigen::Map<Eigen::Vector3d> vertex(int i) {
    return Eigen::Map<Eigen::Vector3d>(positions.data() + 3 * i);
  }
};

}  // namespace cdsp

#endif  // CDSP_CORE_MESH_H_
