#include "cdsp/curvature/regions.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "cdsp/core/errors.h"

namespace cdsp {

namespace {

// One region after another over the same scratch marks, reset after each
// region so that the work per region is proportional to its size.
class RegionBuilder {
 public:
  RegionBuilder(const Mesh& reference, const MeshTopology& topology,
                double radius, RegionReach reach)
      : reference_(reference),
        topology_(topology),
        radius_(radius),
        radius2_(radius * radius),
        reach_(reach),
        face_hits_(reference.num_faces(), 0),
        edge_hits_(topology.num_edges(), 0),
        is_member_(topology.num_vertices, 0),
        is_dependency_(topology.num_vertices, 0) {}

  // Appends v's region (members, faces and edges with their hits,
  // dependencies) to `regions`.
  void Add(int v, RegionSet& regions) {
    if (reach_ == RegionReach::kGeodesic)
      CollectMembersAlongTheSurface(v);
    else
      CollectMembers(v);
    CountHits();
    EmitFacesAndEdges(regions);
    std::sort(dependencies_.begin(), dependencies_.end());
    for (int w : dependencies_) is_dependency_[w] = 0;
    regions.dependencies.insert(regions.dependencies.end(),
                                dependencies_.begin(), dependencies_.end());
    std::sort(members_.begin(), members_.end());
    for (int u : members_) is_member_[u] = 0;
    if (touched_faces_.empty())
      members_.clear();  // an unreferenced vertex has no cell
    regions.members.insert(regions.members.end(), members_.begin(),
                           members_.end());
  }

 private:
  // Breadth-first through the vertices within the radius of v.
  void CollectMembers(int v) {
    members_.assign(1, v);
    is_member_[v] = 1;
    for (std::size_t head = 0; head < members_.size(); ++head) {
      const int u = members_[head];
      for (int k = topology_.vertex_edge_offsets[u];
           k < topology_.vertex_edge_offsets[u + 1]; ++k) {
        const int w = topology_.Neighbor(topology_.vertex_edges[k], u);
        if (is_member_[w] ||
            (reference_.vertex(w) - reference_.vertex(v)).squaredNorm() >
                radius2_)
          continue;
        is_member_[w] = 1;
        members_.push_back(w);
      }
    }
  }

  // Dijkstra's order from v, each vertex's distance the shorter of the
  // path along an edge from a settled neighbour and fast marching's update
  // across a face from two settled corners; members: within the radius.
  void CollectMembersAlongTheSurface(int v) {
    members_.assign(1, v);
    is_member_[v] = 1;
    if (distance_.empty())
      distance_.assign(topology_.num_vertices,
                       std::numeric_limits<double>::infinity());
    if (settled_.empty()) settled_.assign(topology_.num_vertices, 0);
    distance_[v] = 0;
    using Entry = std::pair<double, int>;
    std::vector<Entry> heap{{0.0, v}};
    const auto later = std::greater<Entry>();
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const int u = heap.back().second;
      heap.pop_back();
      if (settled_[u]) continue;
      settled_[u] = 1;
      for (int k = topology_.vertex_face_offsets[u];
           k < topology_.vertex_face_offsets[u + 1]; ++k) {
        const auto& face = topology_.faces[topology_.vertex_faces[k]];
        for (int corner = 0; corner < 3; ++corner) {
          const int x = face[corner];
          if (x == u || settled_[x]) continue;
          const int y = face[(corner + 1) % 3] == u ? face[(corner + 2) % 3]
                                                    : face[(corner + 1) % 3];
          double d = distance_[u] + (vertex(x) - vertex(u)).norm();
          if (settled_[y]) d = std::min(d, ThroughFace(u, y, x));
          if (!(d <= radius_) || !(d < distance_[x])) continue;
          if (!is_member_[x]) {
            is_member_[x] = 1;
            members_.push_back(x);
          }
          distance_[x] = d;
          heap.push_back({d, x});
          std::push_heap(heap.begin(), heap.end(), later);
        }
      }
    }
    for (int u : members_) {
      distance_[u] = std::numeric_limits<double>::infinity();
      settled_[u] = 0;
    }
  }

  // The distance to x of the source that is distance_[a] from a and
  // distance_[b] from b, unfolded into the plane of the face (a, b, x) on
  // the far side of ab; infinity when the straight path from that source
  // to x does not cross the edge ab (the edge paths then hold).
  double ThroughFace(int a, int b, int x) const {
    const Eigen::Vector3d ab = vertex(b) - vertex(a), ax = vertex(x) - vertex(a);
    const double length = ab.norm();
    const double da = distance_[a], db = distance_[b];
    if (!(length > 0)) return std::numeric_limits<double>::infinity();
    const double x_along = ax.dot(ab) / length;
    const double x_across = (ax - x_along / length * ab).norm();
    const double s_along = (da * da - db * db + length * length) / (2 * length);
    const double s_across2 = da * da - s_along * s_along;
    if (!(s_across2 >= 0) || !(x_across > 0))
      return std::numeric_limits<double>::infinity();
    const double s_across = -std::sqrt(s_across2);
    const double t = -s_across / (x_across - s_across);
    const double crossing = s_along + t * (x_along - s_along);
    if (crossing < 0 || crossing > length)
      return std::numeric_limits<double>::infinity();
    return std::hypot(x_along - s_along, x_across - s_across);
  }

  Eigen::Vector3d vertex(int v) const { return reference_.vertex(v); }

  // How many members each face and edge around them has.
  void CountHits() {
    touched_faces_.clear();
    touched_edges_.clear();
    dependencies_.clear();
    for (int u : members_) {
      for (int k = topology_.vertex_face_offsets[u];
           k < topology_.vertex_face_offsets[u + 1]; ++k) {
        const int f = topology_.vertex_faces[k];
        if (face_hits_[f]++ == 0) touched_faces_.push_back(f);
      }
      for (int k = topology_.vertex_edge_offsets[u];
           k < topology_.vertex_edge_offsets[u + 1]; ++k) {
        const int e = topology_.vertex_edges[k];
        if (edge_hits_[e]++ == 0) touched_edges_.push_back(e);
      }
    }
  }

  // The faces (whose vertices are the dependencies) and the interior edges.
  void EmitFacesAndEdges(RegionSet& regions) {
    for (int f : touched_faces_) {
      regions.faces.push_back({f, face_hits_[f]});
      face_hits_[f] = 0;
      for (int w : topology_.faces[f]) {
        if (is_dependency_[w]) continue;
        is_dependency_[w] = 1;
        dependencies_.push_back(w);
      }
    }
    for (int e : touched_edges_) {
      if (!topology_.edges[e].is_boundary())
        regions.edges.push_back({e, edge_hits_[e]});
      edge_hits_[e] = 0;
    }
  }

  const Mesh& reference_;
  const MeshTopology& topology_;
  const double radius_, radius2_;
  const RegionReach reach_;
  std::vector<int> face_hits_, edge_hits_;
  std::vector<char> is_member_, is_dependency_, settled_;
  std::vector<double> distance_;  // along the surface, +∞ outside a region
  std::vector<int> members_, touched_faces_, touched_edges_, dependencies_;
};

// Regions of one mesh are alike in size: after a sample of `sampled`,
// reserve for all `total` so that the arrays grow without repeated copying.
void ReserveLikeTheSample(int sampled, int total, RegionSet& regions) {
  const double grow = 1.1 * total / sampled;
  for (auto* array : {&regions.edges, &regions.faces})
    array->reserve(static_cast<std::size_t>(grow * array->size()));
  for (auto* array : {&regions.dependencies, &regions.members})
    array->reserve(static_cast<std::size_t>(grow * array->size()));
}

RegionSet BuildRegionRange(const Mesh& reference, const MeshTopology& topology,
                           double radius, RegionReach reach, int first,
                           int last) {
  RegionSet regions;
  regions.radius = radius;
  regions.reach = reach;
  for (auto* offsets : {&regions.edge_offsets, &regions.face_offsets,
                        &regions.dependency_offsets, &regions.member_offsets}) {
    offsets->reserve(last - first + 1);
    offsets->push_back(0);
  }
  RegionBuilder builder(reference, topology, radius, reach);
  for (int v = first; v < last; ++v) {
    if (v - first == 256 && last - first > 512)
      ReserveLikeTheSample(256, last - first, regions);
    builder.Add(v, regions);
    regions.edge_offsets.push_back(static_cast<int>(regions.edges.size()));
    regions.face_offsets.push_back(static_cast<int>(regions.faces.size()));
    regions.dependency_offsets.push_back(
        static_cast<int>(regions.dependencies.size()));
    regions.member_offsets.push_back(static_cast<int>(regions.members.size()));
  }
  return regions;
}

// Appends `part` (offsets from 0) to `whole`.
void AppendRegions(const RegionSet& part, RegionSet& whole) {
  auto append = [](const auto& items, const std::vector<int>& offsets,
                   auto& all_items, std::vector<int>& all_offsets) {
    const int base = static_cast<int>(all_items.size());
    all_items.insert(all_items.end(), items.begin(), items.end());
    for (std::size_t k = 1; k < offsets.size(); ++k)
      all_offsets.push_back(base + offsets[k]);
  };
  append(part.edges, part.edge_offsets, whole.edges, whole.edge_offsets);
  append(part.faces, part.face_offsets, whole.faces, whole.face_offsets);
  append(part.dependencies, part.dependency_offsets, whole.dependencies,
         whole.dependency_offsets);
  append(part.members, part.member_offsets, whole.members,
         whole.member_offsets);
}

}  // namespace

RegionSet BuildRegions(const Mesh& reference, const MeshTopology& topology,
                       double radius, RegionReach reach) {
  // Regions are independent: build ranges of vertices on all cores and
  // join them in order, so the result does not depend on the thread count.
  const int n = topology.num_vertices;
  if (topology.faces.size() >= (1u << 30) ||
      topology.edges.size() >= (1u << 30))
    throw InvalidInputError("BuildRegions: more than 2^30 faces or edges");
  // A NaN radius would make every region its whole component (quadratic
  // memory), and a negative one would act as positive.
  if (!(radius >= 0) || !std::isfinite(radius))
    throw InvalidInputError(
        "BuildRegions: the radius must be a finite number, not negative");
  const int threads = static_cast<int>(std::clamp<unsigned>(
      std::min<unsigned>(std::thread::hardware_concurrency(), n / 2048 + 1), 1,
      16));
  std::vector<RegionSet> parts(threads);
  std::vector<std::thread> workers;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      try {
        parts[t] = BuildRegionRange(
            reference, topology, radius, reach,
            static_cast<int>(static_cast<long long>(n) * t / threads),
            static_cast<int>(static_cast<long long>(n) * (t + 1) / threads));
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        failure = std::current_exception();
      }
    });
  }
  for (auto& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
  if (threads == 1) return std::move(parts[0]);
  RegionSet regions;
  regions.radius = radius;
  regions.reach = reach;
  std::size_t edges = 0, faces = 0, dependencies = 0, members = 0;
  for (const RegionSet& part : parts) {
    edges += part.edges.size();
    faces += part.faces.size();
    dependencies += part.dependencies.size();
    members += part.members.size();
  }
  regions.edges.reserve(edges);
  regions.faces.reserve(faces);
  regions.dependencies.reserve(dependencies);
  regions.members.reserve(members);
  for (auto* offsets : {&regions.edge_offsets, &regions.face_offsets,
                        &regions.dependency_offsets, &regions.member_offsets}) {
    offsets->reserve(n + 1);
    offsets->push_back(0);
  }
  for (RegionSet& part : parts) {
    AppendRegions(part, regions);
    part = RegionSet();  // free as we go
  }
  return regions;
}

int RegionSet::dependency_slot(int v, int vertex) const {
  const int* begin = dependencies_of(v);
  return static_cast<int>(
      std::lower_bound(begin, begin + num_dependencies(v), vertex) - begin);
}

double AverageOneRingRadius(const Mesh& mesh, const MeshTopology& topology) {
  double sum = 0;
  int counted = 0;
  for (int v = 0; v < topology.num_vertices; ++v) {
    const int begin = topology.vertex_edge_offsets[v];
    const int end = topology.vertex_edge_offsets[v + 1];
    if (begin == end) continue;
    double ring = 0;
    for (int k = begin; k < end; ++k)
      ring += (mesh.vertex(topology.Neighbor(topology.vertex_edges[k], v)) -
               mesh.vertex(v))
                  .norm();
    sum += ring / (end - begin);
    ++counted;
  }
  return counted > 0 ? sum / counted : 0;
}

}  // namespace cdsp
