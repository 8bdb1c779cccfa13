#ifndef CDSP_CORE_SHAPE_SANITY_H_
#define CDSP_CORE_SHAPE_SANITY_H_

// Whether a deformed mesh still looks like a surface a person would keep:
// two scale-free measures of the result against its input that stay near 1
// for any smooth deformation, however large (a rescaling, a bend, a blob
// blown up to a sphere), and rise where a vertex is flung out or a spike
// grows. σ cannot see either: a flung vertex's huge cells make its
// curvature small, which is what many edits ask for.

#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"

namespace cdsp {

/// An edge stretched more than this many times its surroundings counts as
/// flung (ShapeSanity::stretched_edges).
inline constexpr double kStretchContrastLimit = 3;
/// A vertex displaced more than this many of its edge lengths away from
/// its surroundings' displacement counts as rough
/// (ShapeSanity::rough_vertices).
inline constexpr double kRoughnessLimit = 5;

/// The two measures, for the report.
///
/// Stretch contrast of an edge e = (i, j): r_e = |e| in the result / L_e,
/// L_e the larger of |e| in the input and half the mean input length of the
/// endpoints' edges (a sliver's short edge that opens up to an ordinary
/// length makes a better triangle, not a spike); m_v = the geometric mean
/// of r over the edges of v's faces (its spokes and the rim of its
/// one-ring); contrast_e = r_e / min(m_i, m_j). 1 where the mesh stretches
/// evenly, whatever the stretch.
///
/// Displacement roughness of a vertex v: |d_v − mean of d over the other
/// vertices within three edges of v| / the mean input length of v's edges,
/// d = result − input. Small where the displacement is smooth at the scale
/// of three rings; a vertex flung out by k edge lengths scores about k.
struct ShapeSanity {
  double max_stretch_contrast = 1;
  int worst_edge = -1;       ///< index into MeshTopology::edges; −1: none
  int stretched_edges = 0;   ///< edges above kStretchContrastLimit
  double max_roughness = 0;  ///< displacement roughness
  int worst_vertex = -1;     ///< −1: none
  int rough_vertices = 0;    ///< vertices above kRoughnessLimit
  /// Per vertex: the largest contrast of its edges, and its roughness (0
  /// for unreferenced vertices): what plots colour.
  std::vector<double> vertex_contrast, vertex_roughness;
  /// The vertices of stretched edges and the rough vertices, ascending:
  /// what plots and reports mark.
  std::vector<int> flagged_vertices;
};

/// Measures `result` against `input` (same vertices and faces; `topology`
/// is theirs). Edges of zero input length are skipped.
ShapeSanity MeasureShapeSanity(const Mesh& input, const Mesh& result,
                               const MeshTopology& topology);

}  // namespace cdsp

#endif  // CDSP_CORE_SHAPE_SANITY_H_
