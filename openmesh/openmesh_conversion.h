#ifndef CDSP_OPENMESH_OPENMESH_CONVERSION_H_
#define CDSP_OPENMESH_OPENMESH_CONVERSION_H_

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// OpenMesh traits with double-precision points and normals.
struct OpenMeshDoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

/// The OpenMesh triangle mesh cdsp converts to and from, for use with
/// OpenMesh's own algorithms (smoothers, decimaters, ...).
using OpenMeshTriangleMesh =
    OpenMesh::TriMesh_ArrayKernelT<OpenMeshDoubleTraits>;

/// Copies `mesh` into OpenMesh: vertex i becomes vertex handle i, face f
/// face handle f. Throws InvalidInputError when OpenMesh's halfedge
/// structure cannot hold a face (non-manifold or inconsistently oriented
/// meshes; ValidateMesh reports these first).
OpenMeshTriangleMesh ToOpenMesh(const Mesh& mesh);

/// Copies an OpenMesh triangle mesh back, in handle order. Elements marked
/// deleted but not yet garbage-collected are refused (InvalidInputError).
Mesh FromOpenMesh(const OpenMeshTriangleMesh& mesh);

/// `mesh` refined `steps` times by OpenMesh's √3 subdivision (Kobbelt
/// 2000): each step triples the faces and smooths the old vertices, so the
/// refined mesh of a real model is a larger input of the same shape (for
/// scale tests). Throws as ToOpenMesh does.
Mesh Sqrt3Subdivide(const Mesh& mesh, int steps);

/// A mesh simplified by halfedge collapses, with where each vertex went:
/// every vertex of `mesh` is one of the input's, at the same position.
struct DecimatedMesh {
  Mesh mesh;
  /// Per vertex of `mesh`: its index in the input.
  std::vector<int> kept;
  /// Per input vertex: the vertex of `mesh` it was collapsed into, through
  /// however many collapses (itself, for a kept vertex). The input's
  /// vertices that share one are its cluster.
  std::vector<int> cluster;
};

/// `mesh` simplified to `vertices` vertices by OpenMesh's decimater: edge
/// collapses ordered by the quadric error (Garland and Heckbert 1997),
/// none that flips a face normal by more than 60° or makes a triangle's
/// aspect ratio exceed 5 (where such a collapse is the only one left, the
/// decimation stops early). Each collapse removes one vertex and keeps the
/// other where it is. Throws as ToOpenMesh does, and InvalidInputError for
/// a target below 4 vertices.
DecimatedMesh DecimateKeeping(const Mesh& mesh, int vertices);

/// DecimateKeeping's mesh alone: the smaller mesh of a real model, for
/// tests and quick runs.
Mesh Decimate(const Mesh& mesh, int vertices);

}  // namespace cdsp

#endif  // CDSP_OPENMESH_OPENMESH_CONVERSION_H_
