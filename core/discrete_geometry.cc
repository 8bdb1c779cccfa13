#include "cdsp/core/discrete_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

#include "cdsp/core/mesh_geometry.h"

namespace cdsp {

bool DihedralAngle(const Hinge& h, double* beta) {
  const Eigen::Vector3d e = h.q - h.p;
  const Eigen::Vector3d m0 = e.cross(h.r - h.p);
  const Eigen::Vector3d m1 = (h.p - h.q).cross(h.s - h.q);
  const double a0 = m0.norm(), a1 = m1.norm(), length = e.norm();
  if (!(a0 > 0) || !(a1 > 0) || !(length > 0)) return false;
  const Eigen::Vector3d n0 = m0 / a0, n1 = m1 / a1;
  *beta = std::atan2(n0.cross(n1).dot(e) / length, n0.dot(n1));
  return true;
}

bool DihedralAngleGradient(const Hinge& h, double* beta,
                           Eigen::Vector3d gradient[4]) {
  const Eigen::Vector3d e = h.q - h.p;
  const Eigen::Vector3d m0 = e.cross(h.r - h.p);  // |m0| = 2 A0 = h0 |e|
  const Eigen::Vector3d m1 = (h.p - h.q).cross(h.s - h.q);
  const double a0 = m0.norm(), a1 = m1.norm(), length2 = e.squaredNorm();
  if (!(a0 > 0) || !(a1 > 0) || !(length2 > 0)) return false;
  const double length = std::sqrt(length2);
  const Eigen::Vector3d n0 = m0 / a0, n1 = m1 / a1;
  *beta = std::atan2(n0.cross(n1).dot(e) / length, n0.dot(n1));
  // −n / h with h = |m| / |e|.
  const Eigen::Vector3d d_r = -n0 * (length / a0);
  const Eigen::Vector3d d_s = -n1 * (length / a1);
  const double lambda_r = (h.r - h.p).dot(e) / length2;
  const double lambda_s = (h.s - h.p).dot(e) / length2;
  gradient[0] = -(1 - lambda_r) * d_r - (1 - lambda_s) * d_s;
  gradient[1] = -lambda_r * d_r - lambda_s * d_s;
  gradient[2] = d_r;
  gradient[3] = d_s;
  return true;
}

double TriangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

bool TriangleAreaGradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, double* area,
                          Eigen::Vector3d gradient[3]) {
  const Eigen::Vector3d m = (b - a).cross(c - a);
  const double twice_area = m.norm();
  if (!(twice_area > 0)) return false;
  const Eigen::Vector3d n = m / twice_area;
  *area = 0.5 * twice_area;
  gradient[0] = 0.5 * n.cross(c - b);
  gradient[1] = 0.5 * n.cross(a - c);
  gradient[2] = 0.5 * n.cross(b - a);
  return true;
}

double CornerAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c) {
  return AngleBetween(b - a, c - a);
}

bool CornerAngleGradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double* angle,
                         Eigen::Vector3d gradient[3]) {
  const Eigen::Vector3d ab = b - a, ca = a - c;
  const Eigen::Vector3d m = ab.cross(c - a);
  const double twice_area = m.norm();
  const double ab2 = ab.squaredNorm(), ca2 = ca.squaredNorm();
  if (!(twice_area > 0) || !(ab2 > 0) || !(ca2 > 0)) return false;
  const Eigen::Vector3d n = m / twice_area;
  *angle = std::atan2(twice_area, -ab.dot(ca));
  gradient[1] = ab.cross(n) / ab2;
  gradient[2] = ca.cross(n) / ca2;
  gradient[0] = -gradient[1] - gradient[2];
  return true;
}

}  // namespace cdsp
