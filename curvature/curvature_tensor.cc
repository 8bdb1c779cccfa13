#include "cdsp/curvature/curvature_tensor.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "cdsp/core/discrete_geometry.h"

namespace cdsp {

namespace {

// β |e| ē ēᵀ = β e eᵀ / |e|: the one expression both evaluation paths use,
// so that K is the same to the bit with or without the derivative.
Eigen::Matrix3d EdgeTerm(double beta, const Eigen::Vector3d& e, double length) {
  return (beta / length) * (e * e.transpose());
}

// |B| = Σ_f B_f A_f (Eq. 25, 26); false on a zero-area face.
bool RegionArea(const MeshTopology& topology, const RegionSet& regions, int v,
                const double* const* positions, double* area) {
  *area = 0;
  for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1]; ++k) {
    const RegionElement& element = regions.faces[k];
    const auto& face = topology.faces[element.index()];
    auto point = [&](int c) {
      return Eigen::Map<const Eigen::Vector3d>(
          positions[regions.dependency_slot(v, face[c])]);
    };
    const double face_area = TriangleArea(point(0), point(1), point(2));
    if (!(face_area > 0)) return false;
    *area += element.hits() / 3.0 * face_area;
  }
  return true;
}

// |B| and ∂|B|/∂x per dependency (Eq. 26).
bool RegionAreaGradient(const MeshTopology& topology, const RegionSet& regions,
                        int v, const double* const* positions, double* area,
                        std::vector<Eigen::Vector3d>* gradient) {
  gradient->assign(regions.num_dependencies(v), Eigen::Vector3d::Zero());
  *area = 0;
  for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1]; ++k) {
    const RegionElement& element = regions.faces[k];
    const double fraction = element.hits() / 3.0;
    const auto& face = topology.faces[element.index()];
    const int s[3] = {regions.dependency_slot(v, face[0]),
                      regions.dependency_slot(v, face[1]),
                      regions.dependency_slot(v, face[2])};
    auto point = [&](int c) {
      return Eigen::Map<const Eigen::Vector3d>(positions[s[c]]);
    };
    double face_area;
    Eigen::Vector3d face_gradient[3];
    if (!TriangleAreaGradient(point(0), point(1), point(2), &face_area,
                              face_gradient))
      return false;
    for (int c = 0; c < 3; ++c)
      (*gradient)[s[c]] += fraction * face_gradient[c];
    *area += fraction * face_area;
  }
  return true;
}

}  // namespace

bool EdgeTensorTerm(const Hinge& hinge, Eigen::Matrix3d* term) {
  double beta;
  if (!DihedralAngle(hinge, &beta)) return false;
  const Eigen::Vector3d e = hinge.q - hinge.p;
  *term = EdgeTerm(beta, e, e.norm());
  return true;
}

TensorStatus EvaluateCurvatureTensor(const MeshTopology& topology,
                                     const RegionSet& regions, int v,
                                     const double* const* positions,
                                     CurvatureTensor* tensor,
                                     TensorDerivativeParts* parts) {
  if (regions.face_offsets[v] == regions.face_offsets[v + 1])
    return TensorStatus::kEmptyRegion;
  auto slot = [&](int vertex) { return regions.dependency_slot(v, vertex); };
  auto point = [&](int s) {
    return Eigen::Map<const Eigen::Vector3d>(positions[s]);
  };
  double area;
  if (parts != nullptr) {
    parts->edges.clear();
    parts->edges.reserve(regions.edge_offsets[v + 1] - regions.edge_offsets[v]);
    if (!RegionAreaGradient(topology, regions, v, positions, &area,
                            &parts->area_gradient))
      return TensorStatus::kDegenerateFace;
  } else if (!RegionArea(topology, regions, v, positions, &area)) {
    return TensorStatus::kDegenerateFace;
  }
  // K̂ = Σ_e β |e ∩ B| ē ēᵀ (Eq. 4), with β's gradient where asked (Eq. 22–24).
  Eigen::Matrix3d weighted = Eigen::Matrix3d::Zero();
  for (int k = regions.edge_offsets[v]; k < regions.edge_offsets[v + 1]; ++k) {
    const RegionElement& element = regions.edges[k];
    const double fraction = element.hits() / 2.0;
    const TopologyEdge& edge = topology.edges[element.index()];
    const int s[4] = {slot(edge.from), slot(edge.to), slot(edge.opposite0),
                      slot(edge.opposite1)};
    const Hinge hinge{point(s[0]), point(s[1]), point(s[2]), point(s[3])};
    if (parts == nullptr) {
      Eigen::Matrix3d term;
      if (!EdgeTensorTerm(hinge, &term)) return TensorStatus::kDegenerateFace;
      weighted += fraction * term;
      continue;
    }
    TensorDerivativeParts::Edge part{
        {s[0], s[1], s[2], s[3]}, fraction, 0, hinge.q - hinge.p, {}};
    if (!DihedralAngleGradient(hinge, &part.beta, part.beta_gradient.data()))
      return TensorStatus::kDegenerateFace;
    weighted += fraction * EdgeTerm(part.beta, part.e, part.e.norm());
    parts->edges.push_back(part);
  }
  tensor->area = area;
  tensor->matrix = weighted / area;
  return TensorStatus::kOk;
}

TensorStatus EvaluateCurvatureTensor(const MeshTopology& topology,
                                     const RegionSet& regions, int v,
                                     const double* const* positions,
                                     CurvatureTensor* tensor,
                                     std::vector<Eigen::Matrix3d>* derivative) {
  if (derivative == nullptr) {
    return EvaluateCurvatureTensor(
        topology, regions, v, positions, tensor,
        static_cast<TensorDerivativeParts*>(nullptr));
  }
  TensorDerivativeParts parts;
  const TensorStatus status =
      EvaluateCurvatureTensor(topology, regions, v, positions, tensor, &parts);
  if (status != TensorStatus::kOk) return status;
  const int num_deps = regions.num_dependencies(v);
  derivative->assign(3 * num_deps, Eigen::Matrix3d::Zero());
  // ∂K̂ (K̂ = |B| K) edge by edge (Eq. 27).
  for (const TensorDerivativeParts::Edge& edge : parts.edges) {
    const Eigen::Vector3d& e = edge.e;
    const double length2 = e.squaredNorm();
    const double length = std::sqrt(length2);
    const Eigen::Matrix3d outer = e * e.transpose() / length2;  // ē ēᵀ
    const double inside = edge.fraction * length;               // |e ∩ B|
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 3; ++c)
        (*derivative)[3 * edge.slots[j] + c] +=
            edge.beta_gradient[j][c] * inside * outer;
    // The endpoints also move |e ∩ B| and ē ēᵀ: ∂/∂q = −∂/∂p.
    const Eigen::Vector3d unit = e / length;
    for (int c = 0; c < 3; ++c) {
      // ∂(e eᵀ)/∂q_c = E_c eᵀ + e E_cᵀ; ∂|e|²/∂q_c = 2 e_c.
      Eigen::Matrix3d d_outer = -outer * (2 * e[c] / length2);
      d_outer.row(c) += e.transpose() / length2;
      d_outer.col(c) += e / length2;
      const Eigen::Matrix3d d_q =
          edge.beta * (edge.fraction * unit[c] * outer + inside * d_outer);
      (*derivative)[3 * edge.slots[1] + c] += d_q;
      (*derivative)[3 * edge.slots[0] + c] -= d_q;
    }
  }
  // ∂K = (∂K̂ − K ∂|B|) / |B| (Eq. 21).
  for (int j = 0; j < num_deps; ++j)
    for (int c = 0; c < 3; ++c)
      (*derivative)[3 * j + c] = ((*derivative)[3 * j + c] -
                                  tensor->matrix * parts.area_gradient[j][c]) /
                                 tensor->area;
  return TensorStatus::kOk;
}

void DirectionalTensorDerivative(const TensorDerivativeParts& parts,
                                 const CurvatureTensor& tensor,
                                 const Eigen::Vector3d* directions, int count,
                                 std::vector<Eigen::Vector3d>* gradient) {
  const int num_deps = static_cast<int>(parts.area_gradient.size());
  gradient->assign(count * num_deps, Eigen::Vector3d::Zero());
  // uᵀ K̂ u = Σ_e (hits/2) β (e · u)² / |e|, differentiated through β and e.
  for (const TensorDerivativeParts::Edge& edge : parts.edges) {
    const Eigen::Vector3d& e = edge.e;
    const double length = e.norm();
    for (int i = 0; i < count; ++i) {
      const double along = e.dot(directions[i]);
      const double weight = along * along / length;  // (e · u)² / |e|
      for (int j = 0; j < 4; ++j)
        (*gradient)[count * edge.slots[j] + i] +=
            edge.fraction * weight * edge.beta_gradient[j];
      // ∂/∂q of (e · u)² / |e|; ∂/∂p is its negative.
      const Eigen::Vector3d d_q = edge.fraction * edge.beta *
                                  ((2 * along / length) * directions[i] -
                                   (weight / (length * length)) * e);
      (*gradient)[count * edge.slots[1] + i] += d_q;
      (*gradient)[count * edge.slots[0] + i] -= d_q;
    }
  }
  // ∂(uᵀ K u) = (∂(uᵀ K̂ u) − uᵀ K u ∂|B|) / |B| (Eq. 21).
  for (int i = 0; i < count; ++i) {
    const double value = directions[i].dot(tensor.matrix * directions[i]);
    for (int j = 0; j < num_deps; ++j) {
      Eigen::Vector3d& g = (*gradient)[count * j + i];
      g = (g - value * parts.area_gradient[j]) / tensor.area;
    }
  }
}

namespace {

// κ1, κ2 as two of K's eigenvalues: the one at `dropped` belongs to the normal.
void KeepTwoEigenvalues(
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& solver, int dropped,
    PrincipalCurvatures* result) {
  const Eigen::Vector3d& lambda = solver.eigenvalues();
  const int a = (dropped + 1) % 3, b = (dropped + 2) % 3;
  result->eigenvalues = lambda;
  result->normal_index = dropped;
  result->k1_index = lambda[a] >= lambda[b] ? a : b;
  result->k2_index = lambda[a] >= lambda[b] ? b : a;
  result->k1 = lambda[result->k1_index];
  result->k2 = lambda[result->k2_index];
  result->u1 = solver.eigenvectors().col(result->k1_index);
  result->u2 = solver.eigenvectors().col(result->k2_index);
}

}  // namespace

PrincipalCurvatures DecomposeCurvatureTensor(
    const Eigen::Matrix3d& tensor, const Eigen::Vector3d& surface_normal,
    PrincipalRule rule) {
  PrincipalCurvatures result;
  const bool has_normal = surface_normal.squaredNorm() > 0;
  if (!has_normal || rule != PrincipalRule::kTangentPlane) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
    int dropped = 0;
    if (has_normal && rule == PrincipalRule::kNormalEigenvector) {
      (solver.eigenvectors().transpose() * surface_normal)
          .cwiseAbs()
          .maxCoeff(&dropped);
    } else {
      solver.eigenvalues().cwiseAbs().minCoeff(&dropped);
    }
    KeepTwoEigenvalues(solver, dropped, &result);
    if (!has_normal) {
      // The swap: the eigenvector of κ1's eigenvalue spans the minimal
      // direction.
      result.d1 = result.u2;
      result.d2 = result.u1;
      result.normal = solver.eigenvectors().col(dropped);
      return result;
    }
  }
  result.normal = surface_normal.normalized();
  Eigen::Matrix<double, 3, 2> tangent;
  tangent.col(0) = result.normal.unitOrthogonal();
  tangent.col(1) = result.normal.cross(tangent.col(0));
  const Eigen::Matrix2d restricted = tangent.transpose() * tensor * tangent;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> plane(restricted);
  // Ascending: the smaller restricted eigenvalue's vector is κ1's direction.
  result.d1 = (tangent * plane.eigenvectors().col(0)).normalized();
  result.d2 = (tangent * plane.eigenvectors().col(1)).normalized();
  if (rule == PrincipalRule::kTangentPlane) {
    result.k1 = plane.eigenvalues()[1];
    result.k2 = plane.eigenvalues()[0];
    result.u1 = result.d2;
    result.u2 = result.d1;
  }
  return result;
}

Eigen::Vector3d RegionFaceNormal(const MeshTopology& topology,
                                 const RegionSet& regions, int v,
                                 const double* const* positions) {
  auto point = [&](int vertex) {
    return Eigen::Map<const Eigen::Vector3d>(
        positions[regions.dependency_slot(v, vertex)]);
  };
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1]; ++k) {
    const auto& f = topology.faces[regions.faces[k].index()];
    const Eigen::Vector3d a = point(f[0]);
    normal += (point(f[1]) - a).cross(point(f[2]) - a);
  }
  return normal;
}

void RegionFaceNormalDerivative(const MeshTopology& topology,
                                const RegionSet& regions, int v,
                                const double* const* positions,
                                std::vector<Eigen::Vector3d>* edges) {
  edges->assign(regions.num_dependencies(v), Eigen::Vector3d::Zero());
  for (int k = regions.face_offsets[v]; k < regions.face_offsets[v + 1]; ++k) {
    const auto& f = topology.faces[regions.faces[k].index()];
    const int s[3] = {regions.dependency_slot(v, f[0]),
                      regions.dependency_slot(v, f[1]),
                      regions.dependency_slot(v, f[2])};
    const Eigen::Map<const Eigen::Vector3d> a(positions[s[0]]),
        b(positions[s[1]]), c(positions[s[2]]);
    // N_f = (b − a) × (c − a): dN_f = δa × (b − c) + δb × (c − a) + δc × (a −
    // b).
    (*edges)[s[0]] += b - c;
    (*edges)[s[1]] += c - a;
    (*edges)[s[2]] += a - b;
  }
}

}  // namespace cdsp
