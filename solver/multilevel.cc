#include "cdsp/solver/multilevel.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <utility>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/shape_energy.h"

namespace cdsp {

int LevelCount(int vertices, const ReconstructionOptions& options) {
  if (options.levels > 0) return options.levels;
  if (vertices <=
      std::max(options.single_level_vertices, options.coarsest_vertices))
    return 1;
  const double steps =
      std::log(static_cast<double>(vertices) / options.coarsest_vertices) /
      std::log(kLevelRatio);
  return 1 + static_cast<int>(std::ceil(steps - 1e-9));
}

std::vector<int> LevelSizes(int vertices, int coarsest, int levels) {
  std::vector<int> sizes{vertices};
  if (levels < 2) return sizes;
  // Each level must be well below the one above it: a level count too
  // large for the mesh and `coarsest` (less than half per level) is served
  // with kLevelRatio per level instead.
  const double smallest =
      std::max(4.0, vertices >= std::pow(2.0, levels - 1) * coarsest
                        ? coarsest
                        : vertices / std::pow(kLevelRatio, levels - 1));
  const double ratio = std::pow(smallest / vertices, 1.0 / (levels - 1));
  for (int i = 1; i < levels; ++i)
    sizes.push_back(
        static_cast<int>(std::lround(vertices * std::pow(ratio, i))));
  return sizes;
}

std::vector<DecimatedMesh> BuildLevels(const Mesh& mesh,
                                       const std::vector<int>& sizes) {
  std::vector<DecimatedMesh> levels;
  for (std::size_t i = 1; i < sizes.size(); ++i)
    levels.push_back(
        DecimateKeeping(i == 1 ? mesh : levels.back().mesh, sizes[i]));
  return levels;
}

namespace {

// One principal curvature's coarse targets: the coarse original plus the
// area-weighted mean change over the cluster's fine vertices with a target.
void TransferChange(const std::vector<double>& fine_target,
                    const std::vector<double>& fine_original,
                    const std::vector<std::uint8_t>& fine_mask,
                    std::uint8_t bit, const std::vector<double>& fine_areas,
                    const std::vector<int>& cluster,
                    const std::vector<double>& coarse_original,
                    std::vector<double>& coarse_target,
                    std::vector<std::uint8_t>& coarse_mask) {
  const std::size_t coarse = coarse_original.size();
  std::vector<double> change(coarse, 0), weight(coarse, 0);
  for (std::size_t v = 0; v < cluster.size(); ++v) {
    if (cluster[v] < 0 || !(fine_mask[v] & bit)) continue;
    // A vertex of no area (unreferenced) still counts, a little.
    const double a = std::max(fine_areas[v], 1e-300);
    change[cluster[v]] += a * (fine_target[v] - fine_original[v]);
    weight[cluster[v]] += a;
  }
  for (std::size_t c = 0; c < coarse; ++c) {
    coarse_target[c] = coarse_original[c];
    if (weight[c] == 0) continue;
    coarse_target[c] += change[c] / weight[c];
    coarse_mask[c] |= bit;
  }
}

}  // namespace

MultiScaleTargets CoarseTargets(
    const MultiScaleTargets& fine_targets,
    const std::vector<CurvatureField>& fine_original,
    const std::vector<double>& fine_areas, const std::vector<int>& cluster,
    const std::vector<CurvatureField>& coarse_original) {
  MultiScaleTargets coarse;
  for (std::size_t s = 0; s < fine_targets.size(); ++s) {
    const TargetField& fine = fine_targets[s];
    const CurvatureField& original = coarse_original[s];
    TargetField t;
    t.radius = fine.radius;
    t.k1.resize(original.size());
    t.k2.resize(original.size());
    t.mask.assign(original.size(), 0);
    TransferChange(fine.k1, fine_original[s].k1, fine.mask, kTargetK1,
                   fine_areas, cluster, original.k1, t.k1, t.mask);
    TransferChange(fine.k2, fine_original[s].k2, fine.mask, kTargetK2,
                   fine_areas, cluster, original.k2, t.k2, t.mask);
    // Two changes of different size may cross: κ1 ≥ κ2 still.
    for (int c = 0; c < t.size(); ++c)
      if (t.mask[c] == (kTargetK1 | kTargetK2) && t.k1[c] < t.k2[c])
        std::swap(t.k1[c], t.k2[c]);
    coarse.push_back(std::move(t));
  }
  return coarse;
}

namespace {

// The harmonic fill has a kink at every kept vertex, which the fine mesh's
// curvature sees as noise: rounds of averaging each free vertex's
// displacement with its neighbours' smooth it at the clusters' scale (a
// few edges).
constexpr int kCarrySmoothingRounds = 10;
// SmoothCarriedShape's most rounds in all (a diffusion over about 13
// edges).
constexpr int kMaxCarrySmoothingRounds = 320;

void SmoothDisplacement(const MeshTopology& topology,
                        const std::vector<bool>& fixed, int rounds,
                        Eigen::MatrixX3d& displacement) {
  const int n = static_cast<int>(displacement.rows());
  for (int round = 0; round < rounds; ++round) {
    Eigen::MatrixX3d sum = Eigen::MatrixX3d::Zero(n, 3);
    Eigen::VectorXd count = Eigen::VectorXd::Zero(n);
    for (const TopologyEdge& e : topology.edges) {
      sum.row(e.from) += displacement.row(e.to);
      sum.row(e.to) += displacement.row(e.from);
      count(e.from) += 1;
      count(e.to) += 1;
    }
    for (int v = 0; v < n; ++v)
      if (!fixed[v] && count(v) > 0)
        displacement.row(v) =
            0.5 * displacement.row(v) + 0.5 * sum.row(v) / count(v);
  }
}

}  // namespace

std::vector<double> CarryDown(const Mesh& fine, const MeshTopology& topology,
                              const DecimatedMesh& level,
                              const std::vector<double>& coarse_positions,
                              const std::vector<bool>& fixed) {
  const int n = fine.num_vertices();
  // Known displacements: the kept vertices' (their coarse vertex's) and
  // the fixed vertices' (none); the others are unknowns.
  std::vector<int> unknown(n, -1);
  std::vector<bool> known(n, true);
  Eigen::MatrixX3d displacement = Eigen::MatrixX3d::Zero(n, 3);
  std::vector<bool> kept(n, false);
  for (std::size_t c = 0; c < level.kept.size(); ++c) {
    const int v = level.kept[c];
    kept[v] = true;
    if (fixed[v]) continue;
    for (int k = 0; k < 3; ++k)
      displacement(v, k) =
          coarse_positions[3 * c + k] - fine.positions[3 * v + k];
  }
  int unknowns = 0;
  for (const TopologyEdge& e : topology.edges)
    for (int v : {e.from, e.to})
      if (!kept[v] && !fixed[v] && unknown[v] < 0) {
        unknown[v] = unknowns++;
        known[v] = false;
      }
  // The uniform Laplacian over the unknowns, the known neighbours on the
  // right-hand side; the start is each unknown's cluster's displacement.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(unknowns, 3);
  Eigen::MatrixX3d start(unknowns, 3);
  for (const TopologyEdge& e : topology.edges) {
    const int ends[2] = {e.from, e.to};
    for (int side = 0; side < 2; ++side) {
      const int v = ends[side], w = ends[1 - side];
      if (known[v]) continue;
      entries.emplace_back(unknown[v], unknown[v], 1.0);
      if (known[w])
        rhs.row(unknown[v]) += displacement.row(w);
      else
        entries.emplace_back(unknown[v], unknown[w], -1.0);
    }
  }
  for (int v = 0; v < n; ++v)
    if (!known[v])
      start.row(unknown[v]) = displacement.row(level.kept[level.cluster[v]]);
  Eigen::SparseMatrix<double> laplacian(unknowns, unknowns);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>,
                           Eigen::Lower | Eigen::Upper>
      solver;
  solver.setTolerance(1e-10);
  solver.compute(laplacian);
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd solved =
        unknowns > 0
            ? Eigen::VectorXd(solver.solveWithGuess(rhs.col(k), start.col(k)))
            : Eigen::VectorXd();
    for (int v = 0; v < n; ++v)
      if (!known[v]) displacement(v, k) = solved(unknown[v]);
  }
  SmoothDisplacement(topology, fixed, kCarrySmoothingRounds, displacement);
  std::vector<double> positions = fine.positions;
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) positions[3 * v + k] += displacement(v, k);
  return positions;
}

namespace {

// The vertices of faces a solve could not start from (PullBackToValid).
std::vector<bool> InvalidVertices(const ShapeEnergy& energy,
                                  const Mesh& shape) {
  const Mesh& mesh = energy.mesh();
  std::vector<bool> invalid(mesh.num_vertices(), false);
  auto mark = [&](int f) {
    for (int v : mesh.faces[f]) invalid[v] = true;
  };
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool bad = IsZeroAreaFace(shape, f);
    for (int j = 0; j < 3 && !bad; ++j) {
      const auto& face = mesh.faces[f];
      const double angle =
          CornerAngle(shape.vertex(face[j]), shape.vertex(face[(j + 1) % 3]),
                      shape.vertex(face[(j + 2) % 3]));
      bad = !(std::sin(angle) >= std::sin(energy.sliver_angles()[f][j]));
    }
    if (bad) mark(f);
  }
  const MeshTopology& topology = energy.topology();
  for (std::size_t e = 0; e < topology.edges.size(); ++e) {
    const TopologyEdge& edge = topology.edges[e];
    if (edge.is_boundary() ||
        HingeAngle(shape, edge) <= energy.fold_limits()[e])
      continue;
    mark(edge.face0);
    mark(edge.face1);
  }
  return invalid;
}

}  // namespace

int PullBackToValid(const ShapeEnergy& energy, const std::vector<bool>& fixed,
                    std::vector<double>& positions) {
  const Mesh& mesh = energy.mesh();
  Mesh shape = mesh;
  shape.positions = positions;
  std::vector<bool> pulled(mesh.num_vertices(), false);
  // Halving 60 times leaves less than 1e-18 of any displacement.
  for (int round = 0; round <= 60; ++round) {
    const std::vector<bool> invalid = InvalidVertices(energy, shape);
    bool any = false;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (!invalid[v] || fixed[v]) continue;
      any = pulled[v] = true;
      for (int k = 0; k < 3; ++k) {
        double& x = shape.positions[3 * v + k];
        x = round < 60 ? 0.5 * (x + mesh.positions[3 * v + k])
                       : mesh.positions[3 * v + k];
      }
    }
    if (!any) break;
  }
  positions = shape.positions;
  return static_cast<int>(std::count(pulled.begin(), pulled.end(), true));
}

int SmoothCarriedShape(const ShapeEnergy& energy,
                       const std::vector<bool>& fixed,
                       std::vector<double>& positions) {
  const Mesh& mesh = energy.mesh();
  const int n = mesh.num_vertices();
  Eigen::MatrixX3d displacement(n, 3);
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k)
      displacement(v, k) = positions[3 * v + k] - mesh.positions[3 * v + k];
  auto shape_of = [&mesh, n](const Eigen::MatrixX3d& d) {
    std::vector<double> shape = mesh.positions;
    for (int v = 0; v < n; ++v)
      for (int k = 0; k < 3; ++k) shape[3 * v + k] += d(v, k);
    return shape;
  };
  double best = energy.Evaluate(positions.data()).overall.sigma();
  int best_rounds = 0;
  // Doubling the rounds each time: 10 more, then 20, 40, ... (totals 20
  // to kMaxCarrySmoothingRounds with CarryDown's own).
  int rounds = 0;
  for (int more = kCarrySmoothingRounds;
       kCarrySmoothingRounds + rounds + more <= kMaxCarrySmoothingRounds;
       more *= 2) {
    SmoothDisplacement(energy.topology(), fixed, more, displacement);
    rounds += more;
    std::vector<double> shape = shape_of(displacement);
    const double sigma = energy.Evaluate(shape.data()).overall.sigma();
    if (!(sigma > best)) continue;
    best = sigma;
    best_rounds = rounds;
    positions = std::move(shape);
  }
  return best_rounds;
}

}  // namespace cdsp
