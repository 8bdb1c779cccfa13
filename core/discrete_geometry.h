#ifndef CDSP_CORE_DISCRETE_GEOMETRY_H_
#define CDSP_CORE_DISCRETE_GEOMETRY_H_

#include <Eigen/Core>

namespace cdsp {

/// The per-element quantities of the curvature tensor and of the metric
/// terms, with their gradients: the one place where they are written.

/// A hinge: the edge p → q shared by face (p, q, r) and face (q, p, s), both
/// counter-clockwise seen from outside.
struct Hinge {
  Eigen::Vector3d p, q, r, s;
};

/// Signed dihedral angle of a hinge, β = atan2((n0 × n1)·ê, n0·n1), with
/// n0, n1 the unit normals of (p, q, r) and (q, p, s) and ê = (q − p)/|q − p|:
/// positive on a convex crease, negative on a concave one, exact past 90°.
/// Returns false (and leaves `beta` alone) when a face has zero area.
bool DihedralAngle(const Hinge& hinge, double* beta);

/// β and its gradient with respect to p, q, r, s (Bridson, Marino and Fedkiw
/// 2003, in the form of Tamstorf and Grinspun 2013):
///   ∂β/∂r = −n0 / h0,  ∂β/∂s = −n1 / h1  (h: the faces' heights over pq),
///   ∂β/∂p = −(1 − λr) ∂β/∂r − (1 − λs) ∂β/∂s,
///   ∂β/∂q = −λr ∂β/∂r − λs ∂β/∂s,
/// with λ the position of the opposite vertex's projection along pq
/// (0 at p, 1 at q). Returns false when a face has zero area.
bool DihedralAngleGradient(const Hinge& hinge, double* beta,
                           Eigen::Vector3d gradient[4]);

/// Area of triangle (a, b, c).
double TriangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c);

/// Area of triangle (a, b, c) and its gradient with respect to a, b, c
/// (paper Eq. 26: ∂A/∂a = ½ n̄ × (c − b), and cyclically). Returns false
/// when the area is zero (the gradient is then undefined).
bool TriangleAreaGradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, double* area,
                          Eigen::Vector3d gradient[3]);

/// Inner angle of triangle (a, b, c) at a, in [0, π], by atan2 (accurate
/// near 0 and π).
double CornerAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c);

/// The angle at a and its gradient with respect to a, b, c (paper Eq. 28–30):
///   ∂α/∂b = (e_ab × n̄) / |e_ab|²,  ∂α/∂c = (e_ca × n̄) / |e_ca|²,
///   ∂α/∂a = −∂α/∂b − ∂α/∂c,
/// with e_ab = b − a, e_ca = a − c and n̄ the unit normal of (a, b, c).
/// Returns false when the triangle has zero area or an edge at a has zero
/// length.
bool CornerAngleGradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double* angle,
                         Eigen::Vector3d gradient[3]);

}  // namespace cdsp

#endif  // CDSP_CORE_DISCRETE_GEOMETRY_H_
