#ifndef CDSP_CORE_PROCEDURAL_SHAPES_H_
#define CDSP_CORE_PROCEDURAL_SHAPES_H_

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "cdsp/core/mesh.h"

namespace cdsp {

/// A generated mesh together with the exact principal curvatures of the
/// smooth surface it samples, at every vertex.
///
/// Signs follow the library's convention: with outward normals, convex is
/// positive (a sphere of radius r has κ1 = κ2 = 1/r). `d1` is the unit
/// direction of κ1 (maximal curvature), `d2` that of κ2; both are zero at
/// umbilics, where no direction is distinguished.
struct ShapeWithCurvature {
  Mesh mesh;
  std::vector<double> k1;
  std::vector<double> k2;
  std::vector<Eigen::Vector3d> d1;
  std::vector<Eigen::Vector3d> d2;
};

/// Sphere of `radius` centred at the origin: an icosahedron split
/// `subdivisions` times (each split quarters every face) and projected onto
/// the sphere. 10·4^s + 2 vertices: 642 (s=3), 2,562 (4), 10,242 (5),
/// 40,962 (6), 163,842 (7). κ1 = κ2 = 1/radius, umbilic everywhere.
ShapeWithCurvature Icosphere(int subdivisions, double radius);

/// The ellipsoid x²/a² + y²/b² + z²/c² = 1: Icosphere(subdivisions, 1)
/// with each vertex scaled by (a, b, c). Its curvatures are those of the
/// shape operator S = P ∇²F P / |∇F| of F = x²/a² + y²/b² + z²/c² (P the
/// projection onto the tangent plane): κ1 κ2 = 1 / (a²b²c² h⁴) and
/// κ1 + κ2 = (a² + b² + c² − |p|²) / (a²b²c² h³), h² = x²/a⁴ + y²/b⁴ + z²/c⁴.
ShapeWithCurvature Ellipsoid(int subdivisions, double a, double b, double c);

/// Upper half (z ≥ 0) of the sphere of `radius` centred at the origin, an
/// open surface with one boundary loop on z = 0: the pole and `rings`
/// rings of constant polar angle, ring i (1…rings) at angle (π/2)·i/rings
/// with 6i vertices, neighbouring rings joined by triangles of nearly equal
/// shape. 1 + 3·rings·(rings + 1) vertices and 6·rings² faces: 1,801 and
/// 3,456 for 24 rings. κ1 = κ2 = 1/radius, umbilic everywhere.
ShapeWithCurvature Hemisphere(int rings, double radius);

/// Torus around the z axis: the circle of `minor_radius` in the xz-plane
/// centred at (major_radius, 0, 0), swept around z. The grid has
/// `major_segments` × `minor_segments` vertices. At minor angle v,
/// κ1 = 1/r along the small circle and κ2 = cos v / (R + r cos v) along
/// the big one (negative on the inner side).
ShapeWithCurvature Torus(double major_radius, double minor_radius,
                         int major_segments, int minor_segments);

/// Open cylinder x² + y² = radius², z ∈ [−height/2, height/2]: `around`
/// vertices per ring, `along` + 1 rings, two boundary loops.
/// κ1 = 1/radius around the axis, κ2 = 0 along it.
ShapeWithCurvature OpenCylinder(double radius, double height, int around,
                                int along);

/// A function z = f(x, y) with its first and second derivatives, from which
/// the exact curvatures of its graph follow.
struct HeightFunction {
  std::function<double(double, double)> value;
  std::function<Eigen::Vector2d(double, double)> gradient;
  std::function<Eigen::Matrix2d(double, double)> hessian;
};

/// f(x, y) = height · exp(−((x − c_x)² + (y − c_y)²) / (2 width²)), c the
/// bump's `center`.
HeightFunction GaussianBump(
    double height, double width,
    const Eigen::Vector2d& center = Eigen::Vector2d::Zero());

/// The sum of several height functions (values and derivatives add).
HeightFunction SumOf(std::vector<HeightFunction> terms);

/// A mountain for terrain experiments over [−1, 1]²: a main peak of height
/// about 0.6 at (0.1, −0.05) (the highest point), two lower summits, a
/// broad shoulder and eight small knolls on the flanks, all Gaussian bumps.
HeightFunction MountainRange();

/// The graph of `f` over the square [−half_extent, half_extent]², sampled
/// on a regular grid of (resolution + 1)² vertices, each grid square split
/// along its diagonal. Normals point up (+z), so a bump's top is convex
/// (positive curvature). Exact curvatures come from the first and second
/// fundamental forms of the graph.
ShapeWithCurvature HeightField(const HeightFunction& f, double half_extent,
                               int resolution);

}  // namespace cdsp

#endif  // CDSP_CORE_PROCEDURAL_SHAPES_H_
