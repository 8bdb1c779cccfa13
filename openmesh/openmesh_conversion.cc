#include "cdsp/openmesh/openmesh_conversion.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>
#include <string>
#include <vector>

#include "cdsp/core/errors.h"

namespace cdsp {

OpenMeshTriangleMesh ToOpenMesh(const Mesh& mesh) {
  OpenMeshTriangleMesh result;
  result.reserve(mesh.num_vertices(), 3 * mesh.num_faces(), mesh.num_faces());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto p = mesh.vertex(v);
    result.add_vertex(OpenMeshTriangleMesh::Point(p.x(), p.y(), p.z()));
  }
  std::vector<OpenMesh::VertexHandle> corners(3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int index = mesh.faces[f][c];
      if (index < 0 || index >= mesh.num_vertices()) {
        throw InvalidInputError("face " + std::to_string(f) +
                                " refers to vertex " + std::to_string(index) +
                                " of " + std::to_string(mesh.num_vertices()));
      }
      corners[c] = OpenMesh::VertexHandle(index);
    }
    if (!result.add_face(corners).is_valid()) {
      throw InvalidInputError(
          "OpenMesh cannot add face " + std::to_string(f) +
          ": the mesh is non-manifold or inconsistently oriented there");
    }
  }
  return result;
}

Mesh FromOpenMesh(const OpenMeshTriangleMesh& mesh) {
  if (mesh.has_vertex_status() || mesh.has_face_status()) {
    for (const auto v : mesh.all_vertices())
      if (mesh.has_vertex_status() && mesh.status(v).deleted())
        throw InvalidInputError(
            "the OpenMesh mesh has deleted vertices; call garbage_collection() "
            "first");
    for (const auto f : mesh.all_faces())
      if (mesh.has_face_status() && mesh.status(f).deleted())
        throw InvalidInputError(
            "the OpenMesh mesh has deleted faces; call garbage_collection() "
            "first");
  }
  Mesh result;
  result.positions.reserve(3 * mesh.n_vertices());
  for (const auto v : mesh.all_vertices()) {
    const auto& p = mesh.point(v);
    result.positions.insert(result.positions.end(), {p[0], p[1], p[2]});
  }
  result.faces.reserve(mesh.n_faces());
  for (const auto f : mesh.all_faces()) {
    std::array<int, 3> face;
    int c = 0;
    for (const auto v : mesh.fv_range(f)) {
      if (c == 3)
        throw InvalidInputError(
            "the OpenMesh mesh has a face that is not a triangle");
      face[c++] = v.idx();
    }
    result.faces.push_back(face);
  }
  return result;
}

Mesh Sqrt3Subdivide(const Mesh& mesh, int steps) {
  OpenMeshTriangleMesh refined = ToOpenMesh(mesh);
  OpenMesh::Subdivider::Uniform::Sqrt3T<OpenMeshTriangleMesh> subdivider;
  subdivider.attach(refined);
  subdivider(static_cast<std::size_t>(steps));
  subdivider.detach();
  refined.garbage_collection();
  return FromOpenMesh(refined);
}

namespace {

// Records each collapse (the removed vertex and the one it merges into)
// without a say in which collapses happen: a binary module that allows all.
template <class MeshT>
class ModCollapseRecordT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModCollapseRecordT, MeshT, CollapseRecord);
  ModCollapseRecordT(MeshT& mesh) : Base(mesh, true) {}
  void set_record(std::vector<int>* merged_into) { merged_into_ = merged_into; }
  void preprocess_collapse(const CollapseInfo& collapse) override {
    (*merged_into_)[collapse.v0.idx()] = collapse.v1.idx();
  }

 private:
  std::vector<int>* merged_into_ = nullptr;
};

// Follows each vertex's collapses to the vertex that stayed (merged_into
// −1), shortening the chains as it goes.
int Survivor(std::vector<int>& merged_into, int v) {
  int root = v;
  while (merged_into[root] >= 0) root = merged_into[root];
  while (merged_into[v] >= 0) {
    const int next = merged_into[v];
    merged_into[v] = root;
    v = next;
  }
  return root;
}

}  // namespace

DecimatedMesh DecimateKeeping(const Mesh& mesh, int vertices) {
  if (vertices < 4)
    throw InvalidInputError("decimate: the target must be at least 4 vertices");
  OpenMeshTriangleMesh simplified = ToOpenMesh(mesh);
  simplified.request_vertex_status();
  simplified.request_edge_status();
  simplified.request_face_status();
  simplified.request_face_normals();
  simplified.update_face_normals();
  // The garbage collection reorders vertices; the property keeps who is who.
  OpenMesh::VPropHandleT<int> input_index;
  simplified.add_property(input_index);
  for (const auto v : simplified.all_vertices())
    simplified.property(input_index, v) = v.idx();
  std::vector<int> merged_into(mesh.num_vertices(), -1);
  using Decimater = OpenMesh::Decimater::DecimaterT<OpenMeshTriangleMesh>;
  Decimater decimater(simplified);
  OpenMesh::Decimater::ModQuadricT<OpenMeshTriangleMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OpenMeshTriangleMesh>::Handle
      flipping;
  OpenMesh::Decimater::ModAspectRatioT<OpenMeshTriangleMesh>::Handle aspect;
  ModCollapseRecordT<OpenMeshTriangleMesh>::Handle record;
  decimater.add(quadric);
  decimater.add(flipping);
  decimater.add(aspect);
  decimater.add(record);
  decimater.module(quadric).unset_max_err();
  decimater.module(flipping).set_max_normal_deviation(60);
  decimater.module(aspect).set_aspect_ratio(5);
  decimater.module(record).set_record(&merged_into);
  decimater.initialize();
  decimater.decimate_to(static_cast<std::size_t>(vertices));
  simplified.garbage_collection();

  DecimatedMesh result;
  result.mesh = FromOpenMesh(simplified);
  result.kept.resize(simplified.n_vertices());
  std::vector<int> coarse_index(mesh.num_vertices(), -1);
  for (const auto v : simplified.all_vertices()) {
    result.kept[v.idx()] = simplified.property(input_index, v);
    coarse_index[result.kept[v.idx()]] = v.idx();
  }
  result.cluster.resize(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    result.cluster[v] = coarse_index[Survivor(merged_into, v)];
  return result;
}

Mesh Decimate(const Mesh& mesh, int vertices) {
  return DecimateKeeping(mesh, vertices).mesh;
}

}  // namespace cdsp
