#ifndef CDSP_CGAL_ISOTROPIC_REMESHING_H_
#define CDSP_CGAL_ISOTROPIC_REMESHING_H_

// A well-shaped copy of a mesh: CGAL's isotropic remeshing (splits,
// collapses, flips towards valence 6 and tangential relaxation, every new
// position projected back onto the input surface), for a solve that the
// input's own slivers would stall (docs/solver.md, "Poor meshes").

#include "cdsp/core/mesh.h"

namespace cdsp {

struct RemeshOptions {
  /// The edge length the remeshing aims at; 0: the input's mean edge
  /// length, so the working mesh has about as many vertices as the input.
  double edge_length = 0;
  /// Rounds of split, collapse, flip and relaxation.
  int iterations = 5;
  /// Edges whose faces' normals differ by more than this (degrees) are kept
  /// as creases: split and collapsed along themselves, never flipped, their
  /// vertices never moved by the relaxation. Border edges are always kept
  /// so. 180 (the default): none but the borders; on a scanned mesh the
  /// sharp edges are mostly noise beside slivers, and keeping them keeps
  /// the slivers (at 60°, four of five poor meshes tried kept a corner
  /// under 0.1°).
  double feature_angle_degrees = 180;
};

/// The remeshed copy of `mesh` (whose vertices no face references are
/// dropped): every vertex lies on the input surface, borders and creases
/// stay where they are. Throws InvalidInputError for a mesh CGAL cannot hold
/// (a non-manifold vertex or edge) or invalid options.
Mesh RemeshIsotropic(const Mesh& mesh, const RemeshOptions& options = {});

}  // namespace cdsp

#endif  // CDSP_CGAL_ISOTROPIC_REMESHING_H_
