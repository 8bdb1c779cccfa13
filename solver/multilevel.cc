#include "cdsp/solver/multilevel.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/solver/metric_evolution.h"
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

// `mesh`'s positions moved by `displacement` (a row per vertex).
std::vector<double> Displaced(const Mesh& mesh,
                              const Eigen::MatrixX3d& displacement) {
  std::vector<double> positions = mesh.positions;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) positions[3 * v + k] += displacement(v, k);
  return positions;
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
  return Displaced(fine, displacement);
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
  // A carried shape may have collapsed faces, which PullBackToValid (after
  // this) mends: no σ, so any shape with one is better.
  auto sigma_of = [&energy](const std::vector<double>& shape) {
    try {
      return energy.Evaluate(shape.data()).overall.sigma();
    } catch (const DegenerateGeometryError&) {
      return -std::numeric_limits<double>::infinity();
    }
  };
  double best = sigma_of(positions);
  int best_rounds = 0;
  // Doubling the rounds each time: 10 more, then 20, 40, ... (totals 20
  // to kMaxCarrySmoothingRounds with CarryDown's own).
  int rounds = 0;
  for (int more = kCarrySmoothingRounds;
       kCarrySmoothingRounds + rounds + more <= kMaxCarrySmoothingRounds;
       more *= 2) {
    SmoothDisplacement(energy.topology(), fixed, more, displacement);
    rounds += more;
    std::vector<double> shape = Displaced(mesh, displacement);
    const double sigma = sigma_of(shape);
    if (!(sigma > best)) continue;
    best = sigma;
    best_rounds = rounds;
    positions = std::move(shape);
  }
  return best_rounds;
}

namespace {

// Outer iterations a finer level takes, its set-up included (three to
// four on the 339k bunny and the README's, measured): for the estimate of
// the time left.
constexpr double kFinerLevelOuterIterations = 4;

// The options of level `level` of `levels` (`vertices` vertices, started
// `level_start` seconds into the solve): its progress events say which
// level they are from, and their time left counts the finer levels
// (`finer`: their vertices), each at this level's pace per outer
// iteration scaled as an LM iteration's cost grows (n^1.16,
// docs/benchmarks.md).
ReconstructionOptions LevelOptions(const ReconstructionOptions& options,
                                   int level, int levels, int vertices,
                                   std::vector<int> finer, double level_start) {
  ReconstructionOptions level_options = options;
  if (options.progress)
    level_options.progress = [&options, level, levels, vertices, finer,
                              level_start](const ProgressEvent& event) {
      ProgressEvent told = event;
      told.level = level;
      told.levels = levels;
      told.level_vertices = vertices;
      if (told.outer && told.seconds_left >= 0) {
        const double pace =
            (told.seconds - level_start) / (told.outer_iteration + 1);
        for (int n : finer)
          told.seconds_left += kFinerLevelOuterIterations * pace *
                               std::pow(double(n) / vertices, 1.16);
      }
      options.progress(told);
    };
  return level_options;
}

// A coarse level's energy: its mesh, and targets that ask of each coarse
// vertex what `fine`'s ask of its cluster (CoarseTargets).
std::unique_ptr<ShapeEnergy> CoarseEnergy(
    const ShapeEnergy& fine, const Mesh& coarse,
    const std::vector<int>& cluster, const ReconstructionOptions& options) {
  const MeshTopology topology = BuildTopology(coarse);
  std::vector<CurvatureField> original;
  for (const TargetField& t : fine.targets())
    original.push_back(ComputeCurvatureField(
        coarse, topology,
        BuildRegions(coarse, topology, t.radius, options.region_reach),
        options.principal_rule));
  return std::make_unique<ShapeEnergy>(
      coarse,
      CoarseTargets(fine.targets(), fine.originals(), fine.areas(), cluster,
                    original),
      options);
}

LevelReport LevelOf(const ReconstructionReport& r, int vertices,
                    const LevelStart& start,
                    SolveClock::time_point level_start) {
  LevelReport level;
  level.vertices = vertices;
  level.outer_iterations = r.outer_iterations;
  level.lm_iterations = r.lm_iterations;
  level.factorizations = r.factorizations;
  level.start_sigma = start.carried_sigma;
  level.start_kept = start.kept;
  level.pulled_back = start.pulled_back;
  level.carry_smoothing = start.smoothed;
  level.sigma = r.sigma;
  level.stop_reason = r.stop_reason;
  level.seconds = SecondsSince(level_start);
  level.estimated_memory_mb = r.estimated_memory_mb;
  level.linear_solver = r.linear_solver;
  return level;
}

// The hierarchy below the input: the coarse levels (finest first), each
// coarse vertex's input vertex, each input vertex's coarse vertex, and the
// fixed vertices of each level.
struct Hierarchy {
  std::vector<DecimatedMesh> levels;
  std::vector<std::vector<int>> input_vertex, cluster;
  std::vector<std::vector<bool>> fixed;
};

Hierarchy BuildHierarchy(const Mesh& mesh, const std::vector<bool>& fixed,
                         int count, const ReconstructionOptions& options) {
  Hierarchy h;
  try {
    h.levels = BuildLevels(mesh, LevelSizes(mesh.num_vertices(),
                                            options.coarsest_vertices, count));
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(
        std::string("reconstruction: the mesh cannot be decimated for a "
                    "solve on several levels (levels=1 solves it alone): ") +
        e.what());
  }
  for (std::size_t i = 0; i < h.levels.size(); ++i) {
    const DecimatedMesh& level = h.levels[i];
    std::vector<int> input_vertex = level.kept, cluster(mesh.num_vertices());
    std::vector<bool> level_fixed(level.kept.size());
    for (std::size_t c = 0; c < level.kept.size(); ++c) {
      if (i > 0) input_vertex[c] = h.input_vertex[i - 1][level.kept[c]];
      level_fixed[c] = fixed[input_vertex[c]];
    }
    for (int v = 0; v < mesh.num_vertices(); ++v)
      cluster[v] =
          i == 0 ? level.cluster[v] : level.cluster[h.cluster[i - 1][v]];
    h.input_vertex.push_back(std::move(input_vertex));
    h.cluster.push_back(std::move(cluster));
    h.fixed.push_back(std::move(level_fixed));
  }
  return h;
}

// The vertices of the levels finer than coarse level `i`, and the input's.
std::vector<int> FinerSizes(const Hierarchy& h, const Mesh& mesh, int i) {
  std::vector<int> finer;
  for (int j = i - 1; j >= 0; --j)
    finer.push_back(h.levels[j].mesh.num_vertices());
  finer.push_back(mesh.num_vertices());
  return finer;
}

}  // namespace

ReconstructionResult SolveOnLevels(const ShapeEnergy& fine,
                                   const std::vector<bool>& fixed, int count,
                                   const ReconstructionOptions& options,
                                   SolveClock::time_point started) {
  const Mesh& mesh = fine.mesh();
  const Hierarchy h = BuildHierarchy(mesh, fixed, count, options);
  count = static_cast<int>(h.levels.size()) + 1;
  SolveWork work;  // the coarse levels'
  std::vector<LevelReport> reports;
  std::vector<double> positions;  // where the next level starts
  // Each level starts at the trust radius the coarser one ended with: the
  // levels' problems are alike.
  double radius = 0;
  double promised = -std::numeric_limits<double>::infinity();
  double stiffening = 1;
  for (int i = count - 2; i >= 0; --i) {
    const SolveClock::time_point level_start = SolveClock::now();
    const Mesh& coarse = h.levels[i].mesh;
    std::vector<double> solved =
        positions.empty() ? coarse.positions : positions;
    if (!(options.interrupted && options.interrupted())) {
      const std::unique_ptr<ShapeEnergy> energy =
          CoarseEnergy(fine, coarse, h.cluster[i], options);
      LevelStart start;
      if (!positions.empty()) {
        start = {&positions, options.level_sigma_gain, radius};
        start.promised_sigma = promised;
        start.stiffening = stiffening;
        start.keep_any_start = true;
        start.smoothed = SmoothCarriedShape(*energy, h.fixed[i], positions);
        start.pulled_back = PullBackToValid(*energy, h.fixed[i], positions);
      }
      ReconstructionResult r = SolveLevel(
          *energy, h.fixed[i],
          LevelOptions(options, count - 2 - i, count, coarse.num_vertices(),
                       FinerSizes(h, mesh, i), SecondsSince(started)),
          started, &start);
      radius = start.trust_radius;
      stiffening = start.stiffening;
      promised = r.report.sigma;
      work += r.report;
      reports.push_back(
          LevelOf(r.report, coarse.num_vertices(), start, level_start));
      solved = std::move(r.mesh.positions);
    }
    positions =
        i > 0 ? CarryDown(h.levels[i - 1].mesh,
                          BuildTopology(h.levels[i - 1].mesh), h.levels[i],
                          solved, h.fixed[i - 1])
              : CarryDown(mesh, fine.topology(), h.levels[0], solved, fixed);
  }
  const SolveClock::time_point level_start = SolveClock::now();
  LevelStart start{&positions, options.level_sigma_gain, radius};
  start.promised_sigma = promised;
  start.stiffening = stiffening;
  start.smoothed = SmoothCarriedShape(fine, fixed, positions);
  start.pulled_back = PullBackToValid(fine, fixed, positions);
  ReconstructionResult result =
      SolveLevel(fine, fixed,
                 LevelOptions(options, count - 1, count, mesh.num_vertices(),
                              {}, SecondsSince(started)),
                 started, &start);
  reports.push_back(
      LevelOf(result.report, mesh.num_vertices(), start, level_start));
  result.report += work;
  result.report.levels = std::move(reports);
  return result;
}

}  // namespace cdsp
