#ifndef CDSP_CORE_MESH_GEOMETRY_H_
#define CDSP_CORE_MESH_GEOMETRY_H_

// The geometry of a mesh's faces, written once: what validation,
// statistics, the solver's checks, rendering and the comparisons measure.
// (The differentiable per-element quantities are in discrete_geometry.h.)

#include <Eigen/Geometry>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegreesPerRadian = 180 / kPi;

/// A face has zero area when twice its area is at most kZeroAreaRatio times
/// its longest edge squared: relative to its own size, so that the test does
/// not depend on the mesh's units. A needle with a 1e-6 rad angle has a
/// ratio near 1e-6; the rounding errors of collinear points, near 1e-16.
inline constexpr double kZeroAreaRatio = 1e-12;

/// (b − a) × (c − a) for face f = (a, b, c): its normal, times twice its
/// area.
Eigen::Vector3d FaceAreaVector(const Mesh& mesh, int f);

/// The area of face f.
double FaceArea(const Mesh& mesh, int f);

/// Each vertex's barycentric cell area: a third of its faces' areas (the
/// curvature regions of radius 0; 0 for unreferenced vertices).
std::vector<double> BarycentricAreas(const Mesh& mesh);

/// Whether face f has zero area (kZeroAreaRatio), or NaN coordinates.
bool IsZeroAreaFace(const Mesh& mesh, int f);

/// The angle between u and w in [0, π], by atan2 (accurate near 0 and π).
double AngleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& w);

/// The mean length of the faces' edges (each interior edge counted twice,
/// a border edge once); 0 without faces.
double MeanEdgeLength(const Mesh& mesh);

/// The smallest inner angle of face f, in degrees.
double SmallestCornerDegrees(const Mesh& mesh, int f);

/// The smallest inner angle of any face, in degrees (180 without faces).
double SmallestAngleDegrees(const Mesh& mesh);

/// The bounding box of the vertices that faces use (unreferenced vertices
/// are not part of the shape); empty for a mesh without faces.
Eigen::AlignedBox3d UsedBoundingBox(const Mesh& mesh);

}  // namespace cdsp

#endif  // CDSP_CORE_MESH_GEOMETRY_H_
