#ifndef CDSP_IO_MESH_VALIDATION_H_
#define CDSP_IO_MESH_VALIDATION_H_

#include <string>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// What can be wrong with a mesh. All but kUnreferencedVertex are errors:
/// cdsp refuses such a mesh rather than guess a repair.
enum class MeshProblemKind {
  kNoFaces,              ///< the file has no faces at all
  kNotATriangle,         ///< a face with more than three vertices
  kTooFewVertices,       ///< a face with fewer than three vertices
  kIndexOutOfRange,      ///< a face refers to a vertex that does not exist
  kNonFiniteCoordinate,  ///< a NaN or infinite coordinate
  kRepeatedIndex,        ///< a face uses one vertex twice
  kZeroArea,             ///< a face whose corners are (numerically) collinear
  kNonManifoldEdge,      ///< an edge shared by more than two faces
  kNonManifoldVertex,    ///< a vertex whose faces form several fans
  kInconsistentOrientation,  ///< two faces traverse their common edge the same
                             ///< way
  kUnreferencedVertex,       ///< a vertex no face uses (allowed: kept in place)
};

/// One kind of problem, how often it occurs and where it first does.
struct MeshProblem {
  MeshProblemKind kind;
  int count = 0;      ///< number of faces, edges or vertices affected
  std::string first;  ///< the first occurrence, e.g. "face 1203 (line 1210) has
                      ///< 4 vertices"
  std::string message;  ///< one line: count, what, and the first occurrence

  bool is_error() const { return kind != MeshProblemKind::kUnreferencedVertex; }
};

/// Everything ValidateMesh found, errors and notes.
struct MeshValidation {
  std::vector<MeshProblem> problems;

  /// True when no problem is an error (unreferenced vertices are allowed).
  bool ok() const;
  /// The problems that are errors.
  std::vector<MeshProblem> errors() const;
};

/// Builds the problem record for `count` occurrences of `kind`, the first
/// being described by `first`.
MeshProblem MakeMeshProblem(MeshProblemKind kind, int count, std::string first);

/// Checks a triangle mesh for every problem of MeshProblemKind except the
/// file-level ones (kNotATriangle, kTooFewVertices, which only a reader
/// sees). Never throws; a mesh that passes can be processed by every cdsp
/// algorithm. Boundaries and several connected components are allowed.
///
/// A face has zero area when twice its area is at most kZeroAreaRatio
/// (core/mesh_geometry.h) times its longest edge squared: its corners are
/// collinear up to rounding. A needle triangle with a 1e-6 rad angle has a
/// ratio of about 1e-6, far above that; rounding errors of collinear points
/// are near 1e-16.
MeshValidation ValidateMesh(const Mesh& mesh);

}  // namespace cdsp

#endif  // CDSP_IO_MESH_VALIDATION_H_
