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

/// Either measure above this marks a spike or a flung vertex a person
/// would see (the spike matrix's bound, docs/solver.md "Spikes"), and is
/// the reconstruction's default shape bound.
inline constexpr double kSpikeLevel = 10;

/// An interior edge whose faces turned apart by more than
/// kCreaseGrowthDegrees, to a bend (the angle between their normals) of
/// more than kCreaseDegrees, is a new crease (ShapeSanity::new_creases):
/// a shard, a facet or a torn rim. A smooth deformation bends each edge by
/// little, however far it goes; an edit that sharpens a crease the input
/// has bends its edges from where they were.
inline constexpr double kCreaseGrowthDegrees = 40;
inline constexpr double kCreaseDegrees = 50;
/// Edges beside an input face with a corner under this (degrees) are not
/// judged: a sliver's normal turns over under any move of its apex, a
/// "crease" no close-up shows.
inline constexpr double kCreaseJudgedAngleDegrees = 5;
/// Whether an edge of `input` is judged for new creases: interior, and
/// beside no corner under kCreaseJudgedAngleDegrees.
bool JudgedForCreases(const Mesh& input, const TopologyEdge& edge);
/// New creases on more than this share of the judged edges are damage a
/// close-up shows (frayed ears, faceted heads: 0.8–1.6 % on the results
/// that showed it, at most 0.16 % on those that did not).
inline constexpr double kCreaseShareLimit = 0.002;

/// The measures, for the report.
///
/// Stretch contrast of an edge e = (i, j): r_e = |e| in the result / L_e,
/// L_e the larger of |e| in the input and half the mean input length of the
/// endpoints' edges (a sliver's short edge that opens up to an ordinary
/// length makes a better triangle, not a spike); m_v = the geometric mean
/// of r over the edges of v's faces (its spokes and the rim of its
/// one-ring); contrast_e = r_e / min(m_i, m_j). 1 where the mesh stretches
/// evenly, whatever the stretch.
///
/// Displacement roughness of a vertex v: |d_v − a(x_v)| / the mean input
/// length of v's edges, d = result − input and a the least-squares affine
/// fit of d over the other vertices within three edges of v. 0 for any
/// affine deformation (a rescaling, a turn, a shear), small where the
/// displacement is smooth at the scale of three rings; a vertex flung out
/// by k edge lengths scores about k.
struct ShapeSanity {
  double max_stretch_contrast = 1;
  int worst_edge = -1;       ///< index into MeshTopology::edges; −1: none
  int stretched_edges = 0;   ///< edges above kStretchContrastLimit
  double max_roughness = 0;  ///< displacement roughness
  int worst_vertex = -1;     ///< −1: none
  int rough_vertices = 0;    ///< vertices above kRoughnessLimit
  /// New creases (kCreaseGrowthDegrees), their share of the judged edges
  /// (interior, beside no sliver: kCreaseJudgedAngleDegrees), and the
  /// largest growth of a judged edge's bend, in degrees, with its edge
  /// (index into MeshTopology::edges; −1: none grew).
  int new_creases = 0;
  double new_crease_share = 0;
  double max_bend_growth_degrees = 0;
  int worst_bend_edge = -1;
  /// Per vertex: the largest contrast of its edges, and its roughness (0
  /// for unreferenced vertices): what plots colour.
  std::vector<double> vertex_contrast, vertex_roughness;
  /// The vertices of stretched edges and of new creases, and the rough
  /// vertices, ascending: what plots and reports mark.
  std::vector<int> flagged_vertices;
};

/// Both measures of shapes against one input, for repeated use (the
/// reconstruction measures every outer iteration): the affine fits'
/// weights depend on the input only and are computed once. `input` and
/// `topology` must outlive the meter.
class ShapeSanityMeter {
 public:
  ShapeSanityMeter(const Mesh& input, const MeshTopology& topology);
  /// The measures at `positions` (3 doubles per vertex of the input).
  ShapeSanity Measure(const double* positions) const;
  /// The larger of the largest stretch contrast and the largest roughness.
  double Worst(const double* positions) const;

 private:
  /// Each edge's contrast, in MeshTopology::edges' order; NaN where L_e is
  /// zero.
  std::vector<double> Contrasts(const double* positions) const;
  double Roughness(const double* positions, int v) const;
  /// Interior edge e's bend at `positions`, in degrees (0 on the boundary
  /// or beside a face of no area).
  double Bend(const double* positions, int e) const;
  /// The new creases into `sanity`; whether each vertex is on one.
  std::vector<char> MeasureCreases(const double* positions,
                                   ShapeSanity& sanity) const;

  const Mesh& input_;
  const MeshTopology& topology_;
  std::vector<double> mean_lengths_;  ///< per vertex, of its input edges
  std::vector<double> lengths_;       ///< L_e per edge
  std::vector<double> input_bends_;   ///< Bend per edge, of the input
  std::vector<char> judged_;          ///< per edge: interior, beside no sliver
  /// The edges of each vertex's faces: ring_edges_[ring_offsets_[v] ..].
  std::vector<int> ring_offsets_, ring_edges_;
  /// Vertex v's fit: Σ fit_weights_[k] d(fit_vertices_[k]) over
  /// k in [fit_offsets_[v], fit_offsets_[v + 1]).
  std::vector<int> fit_offsets_, fit_vertices_;
  std::vector<double> fit_weights_;
};

/// How far a result lies from a similar copy of its input (rescaled,
/// turned, moved): an edit that scales every curvature by c rescales the
/// shape by 1/c, and the displacement alone would call that a large change.
struct ShapeChange {
  /// The scale of the similarity that best maps the input's used vertices
  /// onto the result's (least squares).
  double scale = 1;
  /// The largest distance of a used vertex from its place after that
  /// similarity, measured at the input's size, over the input's
  /// bounding-box diagonal.
  double max_relative = 0;
};
ShapeChange MeasureShapeChange(const Mesh& input, const double* positions);

/// Measures `result` against `input` (same vertices and faces; `topology`
/// is theirs). Edges of zero input length are skipped.
ShapeSanity MeasureShapeSanity(const Mesh& input, const Mesh& result,
                               const MeshTopology& topology);

}  // namespace cdsp

#endif  // CDSP_CORE_SHAPE_SANITY_H_
