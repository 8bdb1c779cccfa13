#ifndef CDSP_CORE_VERTEX_SELECTION_H_
#define CDSP_CORE_VERTEX_SELECTION_H_

// Vertices chosen by where they are: below a plane, the lowest share along
// an axis, the boundary, or by index. The one way every program and the
// Python module choose the vertices a reconstruction holds fixed.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"

namespace cdsp {

/// What to select; the parts add up (a vertex any part selects is in).
struct VertexSelection {
  /// Below a plane: the vertices whose coordinate `below_axis` (0, 1, 2
  /// for x, y, z; −1: none) is less than `below`.
  int below_axis = -1;
  double below = 0;
  /// The lowest `lowest_percent` % along `lowest_axis`: the vertices whose
  /// coordinate is at most that percentile of all vertices' (0: none).
  int lowest_axis = 1;
  double lowest_percent = 0;
  bool boundary = false;      ///< every vertex on a boundary loop
  std::vector<int> vertices;  ///< by index
};

/// Vertices within `radius` of `center` (a ball region).
std::vector<bool> SelectBall(const Mesh& mesh, const Eigen::Vector3d& center,
                             double radius);
/// The vertices `ids`. Throws InvalidInputError for an id that does not
/// exist.
std::vector<bool> SelectVertices(int num_vertices, const std::vector<int>& ids);

/// "AXIS:VALUE" (AXIS x, y or z) as `selection`'s plane; throws
/// InvalidInputError naming `source` for anything else.
void ParseBelow(const std::string& text, const std::string& source,
                VertexSelection& selection);

/// One flag per vertex of `mesh`. Throws InvalidInputError for an index
/// outside the mesh, an axis other than 0, 1, 2 or a percentage outside
/// [0, 100].
std::vector<bool> SelectVertices(const Mesh& mesh, const MeshTopology& topology,
                                 const VertexSelection& selection);

}  // namespace cdsp

#endif  // CDSP_CORE_VERTEX_SELECTION_H_
