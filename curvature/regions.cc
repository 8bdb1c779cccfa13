#include "cdsp/curvature/regions.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "cdsp/core/errors.h"

namespace cdsp {

namespace {

// The regions of vertices [first, last), with offsets from 0.
RegionSet BuildRegionRange(const Mesh& reference, const MeshTopology& topology,
                           double radius, int first, int last) {
  const int n = topology.num_vertices;
  RegionSet regions;
  regions.radius = radius;
  regions.edge_offsets.reserve(last - first + 1);
  regions.face_offsets.reserve(last - first + 1);
  regions.dependency_offsets.reserve(last - first + 1);
  regions.member_offsets.reserve(last - first + 1);
  regions.edge_offsets.push_back(0);
  regions.face_offsets.push_back(0);
  regions.dependency_offsets.push_back(0);
  regions.member_offsets.push_back(0);

  // Scratch marks, reset after each region so that the work per region is
  // proportional to its size.
  std::vector<int> face_hits(reference.num_faces(), 0);
  std::vector<int> edge_hits(topology.num_edges(), 0);
  std::vector<char> is_member(n, 0), is_dependency(n, 0);
  std::vector<int> members, touched_faces, touched_edges, dependencies;
  const double radius2 = radius * radius;

  for (int v = first; v < last; ++v) {
    // Regions of one mesh are alike in size: after a sample, reserve for
    // all so that the arrays grow without repeated copying.
    if (v - first == 256 && last - first > 512) {
      const double grow = 1.1 * (last - first) / 256.0;
      regions.edges.reserve(
          static_cast<std::size_t>(grow * regions.edges.size()));
      regions.faces.reserve(
          static_cast<std::size_t>(grow * regions.faces.size()));
      regions.dependencies.reserve(
          static_cast<std::size_t>(grow * regions.dependencies.size()));
      regions.members.reserve(
          static_cast<std::size_t>(grow * regions.members.size()));
    }
    // Breadth-first through vertices within the radius.
    members.assign(1, v);
    is_member[v] = 1;
    for (std::size_t head = 0; head < members.size(); ++head) {
      const int u = members[head];
      for (int k = topology.vertex_edge_offsets[u];
           k < topology.vertex_edge_offsets[u + 1]; ++k) {
        const int w = topology.Neighbor(topology.vertex_edges[k], u);
        if (is_member[w] ||
            (reference.vertex(w) - reference.vertex(v)).squaredNorm() > radius2)
          continue;
        is_member[w] = 1;
        members.push_back(w);
      }
    }
    touched_faces.clear();
    touched_edges.clear();
    dependencies.clear();
    for (int u : members) {
      for (int k = topology.vertex_face_offsets[u];
           k < topology.vertex_face_offsets[u + 1]; ++k) {
        const int f = topology.vertex_faces[k];
        if (face_hits[f]++ == 0) touched_faces.push_back(f);
      }
      for (int k = topology.vertex_edge_offsets[u];
           k < topology.vertex_edge_offsets[u + 1]; ++k) {
        const int e = topology.vertex_edges[k];
        if (edge_hits[e]++ == 0) touched_edges.push_back(e);
      }
    }
    for (int f : touched_faces) {
      regions.faces.push_back({f, face_hits[f]});
      face_hits[f] = 0;
      for (int w : topology.faces[f]) {
        if (!is_dependency[w]) {
          is_dependency[w] = 1;
          dependencies.push_back(w);
        }
      }
    }
    for (int e : touched_edges) {
      if (!topology.edges[e].is_boundary())
        regions.edges.push_back({e, edge_hits[e]});
      edge_hits[e] = 0;
    }
    std::sort(dependencies.begin(), dependencies.end());
    for (int w : dependencies) is_dependency[w] = 0;
    regions.dependencies.insert(regions.dependencies.end(),
                                dependencies.begin(), dependencies.end());
    std::sort(members.begin(), members.end());
    for (int u : members) is_member[u] = 0;
    if (touched_faces.empty())
      members.clear();  // an unreferenced vertex has no cell
    regions.members.insert(regions.members.end(), members.begin(),
                           members.end());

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
                       double radius) {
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
            reference, topology, radius,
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
