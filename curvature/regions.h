#ifndef CDSP_CURVATURE_REGIONS_H_
#define CDSP_CURVATURE_REGIONS_H_

#include <cstdint>
#include <vector>

#include "cdsp/core/enum_names.h"
#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"

namespace cdsp {

/// How a region's radius is measured from its vertex.
enum class RegionReach {
  /// In space (the paper's): members lie within the radius of v and are
  /// reached from v through members.
  kEuclidean,
  /// Along the surface: members lie within the radius of v by the shortest
  /// path over the faces (fast marching's triangle update on the edge
  /// graph), so a region never crosses a gap between two parts that are
  /// close in space but far apart on the surface.
  kGeodesic,
};
template <>
struct EnumNames<RegionReach> {
  static constexpr std::pair<RegionReach, const char*> kTable[] = {
      {RegionReach::kEuclidean, "euclidean"},
      {RegionReach::kGeodesic, "geodesic"}};
};

/// The reaches in one sentence, for every front end's option help.
inline constexpr char kRegionReachHelp[] =
    "How far regions at scales above 0 and the filters' neighbourhoods "
    "reach: euclidean (within the radius in space, the paper's) or geodesic "
    "(along the surface).";

/// A face or edge of a region with the part of it that lies inside: a face
/// counts with fraction hits/3 (1/3, 2/3 or 1), an edge with hits/2 (1/2 or
/// 1), where `hits` is how many of its vertices are region members. Packed
/// into 32 bits: regions at coarse scales hold hundreds of elements each.
class RegionElement {
 public:
  RegionElement(int index, int hits)
      : packed_((static_cast<std::uint32_t>(index) << 2) |
                static_cast<std::uint32_t>(hits)) {}
  int index() const { return static_cast<int>(packed_ >> 2); }
  int hits() const { return static_cast<int>(packed_ & 3u); }

 private:
  std::uint32_t packed_;
};

/// The regions B(v) of every vertex at one scale (paper §3.1).
///
/// B(v) is the union of the barycentric cells of its members: the vertices
/// reachable from v through vertices within distance `radius` of v (v
/// itself always). The barycentric cell of a vertex is a third of each
/// incident face and half of each incident edge, so radius 0 gives the
/// smallest scale. Membership is topology: it is computed once from a
/// reference shape and kept while vertices move.
struct RegionSet {
  double radius = 0;
  RegionReach reach = RegionReach::kEuclidean;
  /// Interior edges inside B(v) (boundary edges have β = 0 and are left
  /// out): edges[edge_offsets[v] .. edge_offsets[v+1]), in discovery order.
  std::vector<int> edge_offsets;
  std::vector<RegionElement> edges;
  /// Faces inside B(v), for its area.
  std::vector<int> face_offsets;
  std::vector<RegionElement> faces;
  /// The vertices that move K(v), sorted: every vertex of a face that
  /// touches B(v) (at the smallest scale, the closed one-ring).
  std::vector<int> dependency_offsets;
  std::vector<int> dependencies;
  /// Members of B(v), sorted.
  std::vector<int> member_offsets;
  std::vector<int> members;

  int num_regions() const { return static_cast<int>(edge_offsets.size()) - 1; }
  int num_dependencies(int v) const {
    return dependency_offsets[v + 1] - dependency_offsets[v];
  }
  const int* dependencies_of(int v) const {
    return dependencies.data() + dependency_offsets[v];
  }
  /// The position of `vertex` among region v's (sorted) dependencies.
  int dependency_slot(int v, int vertex) const;
};

/// Regions of every vertex of `reference` within `radius` (0: the smallest
/// scale; the same for either reach), measured as `reach` says.
/// Unreferenced vertices get empty regions.
RegionSet BuildRegions(const Mesh& reference, const MeshTopology& topology,
                       double radius,
                       RegionReach reach = RegionReach::kEuclidean);

/// The mesh's average one-ring radius ρ̄, the unit of relative scales: the
/// mean, over vertices with neighbours, of each vertex's mean distance to
/// its one-ring neighbours (on a regular mesh, the mean edge length). A
/// scale of 4 (the paper's cross-scale example) is a radius of 4 ρ̄.
double AverageOneRingRadius(const Mesh& mesh, const MeshTopology& topology);

}  // namespace cdsp

#endif  // CDSP_CURVATURE_REGIONS_H_
