#include "cdsp/curvature/curvature_edits.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/statistics.h"

namespace cdsp {
namespace {

bool Selected(const EditScope& scope, int v) {
  return scope.selection == nullptr || (*scope.selection)[v];
}

void CheckSelection(const TargetField& targets, const EditScope& scope) {
  if (scope.selection != nullptr &&
      static_cast<int>(scope.selection->size()) != targets.size()) {
    throw InvalidInputError(
        "edit: the selection has " + std::to_string(scope.selection->size()) +
        " flags for " + std::to_string(targets.size()) + " vertices");
  }
}

bool BothSet(const TargetField& targets, int v) {
  return targets.mask[v] == (kTargetK1 | kTargetK2);
}

// κ̂1 ≥ κ̂2 wherever both are targets.
void KeepOrdered(TargetField& targets) {
  for (int v = 0; v < targets.size(); ++v) {
    if (BothSet(targets, v) && targets.k1[v] < targets.k2[v])
      std::swap(targets.k1[v], targets.k2[v]);
  }
}

// Applies `change(value)` to every selected target the scope names.
template <typename Change>
void ForEachTarget(TargetField& targets, const EditScope& scope,
                   Change change) {
  CheckSelection(targets, scope);
  for (int v = 0; v < targets.size(); ++v) {
    if (!Selected(scope, v)) continue;
    if (scope.which != Which::kK2 && (targets.mask[v] & kTargetK1))
      targets.k1[v] = change(targets.k1[v]);
    if (scope.which != Which::kK1 && (targets.mask[v] & kTargetK2))
      targets.k2[v] = change(targets.k2[v]);
  }
  KeepOrdered(targets);
}

// Replaces each selected target by `average(v, values)`, `iterations`
// times, on κ1 and κ2 separately.
template <typename Average>
void Smooth(TargetField& targets, const EditScope& scope, int iterations,
            Average average) {
  CheckSelection(targets, scope);
  if (iterations < 0)
    throw InvalidInputError("smoothing: iterations must be >= 0");
  for (int which = 0; which < 2; ++which) {
    if ((which == 0 && scope.which == Which::kK2) ||
        (which == 1 && scope.which == Which::kK1))
      continue;
    std::vector<double>& values = which == 0 ? targets.k1 : targets.k2;
    const std::uint8_t bit = which == 0 ? kTargetK1 : kTargetK2;
    for (int step = 0; step < iterations; ++step) {
      std::vector<double> next = values;
      for (int v = 0; v < targets.size(); ++v)
        if (Selected(scope, v) && (targets.mask[v] & bit))
          next[v] = average(v, values);
      values.swap(next);
    }
  }
  KeepOrdered(targets);
}

void RequireFinite(double value, const char* what) {
  if (!std::isfinite(value))
    throw InvalidInputError(std::string(what) +
                            " must be a finite number, not " +
                            (std::isnan(value) ? "nan"
                             : value > 0       ? "inf"
                                               : "-inf"));
}

}  // namespace

double MedianAbsMeanCurvature(const TargetField& targets) {
  std::vector<double> magnitudes;
  for (int v = 0; v < targets.size(); ++v)
    if (BothSet(targets, v))
      magnitudes.push_back(std::abs(0.5 * (targets.k1[v] + targets.k2[v])));
  return magnitudes.empty() ? 0 : Percentile(magnitudes, 50);
}

TargetField TargetsFromField(const CurvatureField& field,
                             const std::vector<bool>* selection) {
  if (selection != nullptr &&
      static_cast<int>(selection->size()) != field.size()) {
    throw InvalidInputError("targets: the selection has " +
                            std::to_string(selection->size()) + " flags for " +
                            std::to_string(field.size()) + " vertices");
  }
  TargetField targets;
  targets.radius = field.radius;
  targets.k1 = field.k1;
  targets.k2 = field.k2;
  targets.mask.assign(field.size(), 0);
  for (int v = 0; v < field.size(); ++v) {
    if (field.area[v] > 0 && (selection == nullptr || (*selection)[v]))
      targets.mask[v] = kTargetK1 | kTargetK2;
  }
  return targets;
}

TargetField MeshCurvatureTargets(const Mesh& mesh, double radius) {
  const MeshTopology topology = BuildTopology(mesh);
  return TargetsFromField(ComputeCurvatureField(
      mesh, topology, BuildRegions(mesh, topology, radius)));
}

std::vector<bool> RequireSomeVertex(std::vector<bool> selection,
                                    const std::string& what) {
  if (std::find(selection.begin(), selection.end(), true) == selection.end())
    throw InvalidInputError(what + " contains no vertex of the mesh");
  return selection;
}

void MapCurvature(TargetField& targets,
                  const std::function<double(double)>& change,
                  const EditScope& scope) {
  ForEachTarget(targets, scope, change);
}

void ScaleCurvature(TargetField& targets, double factor,
                    const EditScope& scope) {
  RequireFinite(factor, "scale: the factor");
  ForEachTarget(targets, scope, [&](double k) { return factor * k; });
}

void SetCurvature(TargetField& targets, double value, const EditScope& scope) {
  RequireFinite(value, "set: the value");
  ForEachTarget(targets, scope, [&](double) { return value; });
}

void NegateCurvature(TargetField& targets, const EditScope& scope) {
  ForEachTarget(targets, scope, [](double k) { return -k; });
}

void ClampCurvature(TargetField& targets, double low, double high,
                    const EditScope& scope) {
  if (!(low <= high)) {
    char message[160];
    std::snprintf(message, sizeof message,
                  "clamp: the lower bound %g is above the upper bound %g", low,
                  high);
    throw InvalidInputError(message);
  }
  ForEachTarget(targets, scope,
                [&](double k) { return std::clamp(k, low, high); });
}

void EnhanceFeatures(TargetField& targets, double lambda,
                     const EditScope& scope) {
  RequireFinite(lambda, "enhance: the gain");
  CheckSelection(targets, scope);
  for (int v = 0; v < targets.size(); ++v) {
    if (!Selected(scope, v) || !BothSet(targets, v)) continue;
    const bool first_larger =
        std::abs(targets.k1[v]) >= std::abs(targets.k2[v]);
    double& a = first_larger ? targets.k1[v] : targets.k2[v];
    const double b = first_larger ? targets.k2[v] : targets.k1[v];
    const double gain = lambda * (std::abs(a) - std::abs(b));
    a += a >= 0 ? gain : -gain;
  }
  KeepOrdered(targets);
}

void SetFromField(TargetField& targets, const CurvatureField& coarse,
                  const EditScope& scope) {
  if (coarse.size() != targets.size()) {
    throw InvalidInputError(
        "cross-scale: the field has " + std::to_string(coarse.size()) +
        " vertices, the targets " + std::to_string(targets.size()));
  }
  CheckSelection(targets, scope);
  for (int v = 0; v < targets.size(); ++v) {
    if (!Selected(scope, v)) continue;
    if (scope.which != Which::kK2 && (targets.mask[v] & kTargetK1))
      targets.k1[v] = coarse.k1[v];
    if (scope.which != Which::kK1 && (targets.mask[v] & kTargetK2))
      targets.k2[v] = coarse.k2[v];
  }
  KeepOrdered(targets);
}

namespace {

// The bilateral filter's widths, with the defaults of BilateralOptions.
std::pair<double, double> BilateralWidths(const TargetField& targets,
                                          const RegionSet& neighbourhoods,
                                          const BilateralOptions& options) {
  for (const double width : {options.spatial_sigma, options.range_sigma})
    if (!(width >= 0) || !std::isfinite(width))
      throw InvalidInputError(
          "bilateral filter: a width must be a finite number >= 0 (0: its "
          "default), not " +
          FormatNumber(width));
  const double spatial = options.spatial_sigma > 0 ? options.spatial_sigma
                                                   : neighbourhoods.radius / 2;
  if (!(spatial > 0))
    throw InvalidInputError(
        "bilateral filter: the spatial width defaults to half the "
        "neighbourhoods' radius, which is 0");
  if (options.range_sigma > 0) return {spatial, options.range_sigma};
  const double median = MedianAbsMeanCurvature(targets);
  // A flat input has no curvature scale; any width then leaves it flat.
  return {spatial, median > 0 ? median : 1};
}

// Eq. 15's weight φc(|v_i − v_j|) φs(Δκ) of neighbour j for vertex i, from
// the squared curvature difference.
class BilateralWeight {
 public:
  BilateralWeight(const TargetField& targets, const Mesh& mesh,
                  const RegionSet& neighbourhoods,
                  const BilateralOptions& options)
      : mesh_(mesh) {
    if (neighbourhoods.num_regions() != targets.size()) {
      throw InvalidInputError(
          "bilateral filter: the neighbourhoods do not belong to this mesh");
    }
    const auto [spatial_sigma, range_sigma] =
        BilateralWidths(targets, neighbourhoods, options);
    spatial_ = 1 / (2 * spatial_sigma * spatial_sigma);
    range_ = 1 / (2 * range_sigma * range_sigma);
  }

  double operator()(int i, int j, double difference2) const {
    const double distance2 = (mesh_.vertex(i) - mesh_.vertex(j)).squaredNorm();
    return std::exp(-spatial_ * distance2 - range_ * difference2);
  }

 private:
  const Mesh& mesh_;
  double spatial_ = 0, range_ = 0;
};

// κ̂1 d1 d1ᵀ + κ̂2 d2 d2ᵀ.
Eigen::Matrix3d CurvatureTensorOf(double k1, double k2,
                                  const Eigen::Vector3d& d1,
                                  const Eigen::Vector3d& d2) {
  return k1 * d1 * d1.transpose() + k2 * d2 * d2.transpose();
}

// The eigenvalues (larger first) of `tensor` in the plane of d1, d2.
std::pair<double, double> TangentEigenvalues(const Eigen::Matrix3d& tensor,
                                             const Eigen::Vector3d& d1,
                                             const Eigen::Vector3d& d2) {
  Eigen::Matrix<double, 3, 2> plane;
  plane << d1, d2;
  const Eigen::Matrix2d t = plane.transpose() * tensor * plane;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver;
  solver.computeDirect(0.5 * (t + t.transpose()), Eigen::EigenvaluesOnly);
  return {solver.eigenvalues()(1), solver.eigenvalues()(0)};
}

}  // namespace

void BilateralFilter(TargetField& targets, const Mesh& mesh,
                     const RegionSet& neighbourhoods,
                     const BilateralOptions& options, const EditScope& scope) {
  const BilateralWeight weight(targets, mesh, neighbourhoods, options);
  Smooth(targets, scope, options.iterations,
         [&](int i, const std::vector<double>& k) {
           double weighted = 0, total = 0;
           for (int m = neighbourhoods.member_offsets[i];
                m < neighbourhoods.member_offsets[i + 1]; ++m) {
             const int j = neighbourhoods.members[m];
             const double w = weight(i, j, (k[i] - k[j]) * (k[i] - k[j]));
             weighted += w * k[j];
             total += w;
           }
           return total > 0 ? weighted / total : k[i];
         });
}

void TensorBilateralFilter(TargetField& targets, const CurvatureField& frames,
                           const Mesh& mesh, const RegionSet& neighbourhoods,
                           const BilateralOptions& options,
                           const EditScope& scope) {
  const BilateralWeight weight(targets, mesh, neighbourhoods, options);
  if (frames.size() != targets.size())
    throw InvalidInputError(
        "bilateral filter: the curvature field does not belong to this mesh");
  CheckSelection(targets, scope);
  if (options.iterations < 0)
    throw InvalidInputError("smoothing: iterations must be >= 0");
  std::vector<Eigen::Matrix3d> tensors(targets.size());
  for (int v = 0; v < targets.size(); ++v)
    tensors[v] = CurvatureTensorOf(targets.k1[v], targets.k2[v], frames.d1[v],
                                   frames.d2[v]);
  for (int step = 0; step < options.iterations; ++step) {
    const TargetField before = targets;  // the step's range differences
    std::vector<Eigen::Matrix3d> next = tensors;
    for (int i = 0; i < targets.size(); ++i) {
      if (!Selected(scope, i) || !BothSet(targets, i)) continue;
      Eigen::Matrix3d weighted = Eigen::Matrix3d::Zero();
      double total = 0;
      for (int m = neighbourhoods.member_offsets[i];
           m < neighbourhoods.member_offsets[i + 1]; ++m) {
        const int j = neighbourhoods.members[m];
        if (!BothSet(targets, j)) continue;
        const double a = before.k1[i] - before.k1[j],
                     b = before.k2[i] - before.k2[j];
        const double w = weight(i, j, a * a + b * b);
        weighted += w * tensors[j];
        total += w;
      }
      if (!(total > 0)) continue;
      next[i] = weighted / total;
      const auto [k1, k2] =
          TangentEigenvalues(next[i], frames.d1[i], frames.d2[i]);
      if (scope.which != Which::kK2) targets.k1[i] = k1;
      if (scope.which != Which::kK1) targets.k2[i] = k2;
    }
    tensors.swap(next);
  }
  KeepOrdered(targets);
}

void LaplacianSmoothing(TargetField& targets, const MeshTopology& topology,
                        int iterations, const EditScope& scope) {
  if (topology.num_vertices != targets.size()) {
    throw InvalidInputError(
        "Laplacian smoothing: the topology does not belong to this mesh");
  }
  Smooth(targets, scope, iterations, [&](int v, const std::vector<double>& k) {
    const int begin = topology.vertex_edge_offsets[v],
              end = topology.vertex_edge_offsets[v + 1];
    if (begin == end) return k[v];
    double sum = 0;
    for (int e = begin; e < end; ++e)
      sum += k[topology.Neighbor(topology.vertex_edges[e], v)];
    return sum / (end - begin);
  });
}

}  // namespace cdsp
