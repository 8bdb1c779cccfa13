#ifndef CDSP_SOLVER_MULTILEVEL_H_
#define CDSP_SOLVER_MULTILEVEL_H_

// The coarse-to-fine solve's pieces (docs/solver.md, "Levels"): the
// hierarchy of decimated meshes, the targets each coarse level is asked
// for, and how a level's solution is carried to the next finer one.

#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/openmesh/openmesh_conversion.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/solve_monitor.h"

namespace cdsp {

/// How many levels a solve of a mesh with `vertices` vertices runs on:
/// `options.levels`, or with 0 as many as bring the coarsest to at most
/// `options.coarsest_vertices` with each level at most kLevelRatio times
/// smaller than the next finer one (1: the mesh alone).
int LevelCount(int vertices, const ReconstructionOptions& options);

/// Each level is at most this many times smaller than the next finer one.
inline constexpr double kLevelRatio = 8;

/// The vertex counts of `levels` levels from `vertices` down to
/// `coarsest`, geometrically spaced, finest first; down to vertices /
/// kLevelRatio^(levels − 1) instead when `coarsest` would leave less than
/// half as many vertices per level.
std::vector<int> LevelSizes(int vertices, int coarsest, int levels);

/// The coarse levels of `mesh`, finest first: each decimated from the one
/// before (the first from `mesh`) to the next of `sizes` (LevelSizes
/// without its first).
std::vector<DecimatedMesh> BuildLevels(const Mesh& mesh,
                                       const std::vector<int>& sizes);

/// The targets of a coarse level: each coarse vertex keeps the coarse
/// mesh's own curvature (`coarse_original`, one field per scale) changed
/// by the mean change the fine targets ask of its cluster, weighted by the
/// fine vertices' `fine_areas`: where the edit asks nothing, nothing is
/// asked; what is asked of a region is asked of the coarse vertices that
/// stand for it, at the same scale. `cluster` maps each fine vertex to its
/// coarse vertex (−1: none). A coarse target is set where any vertex of its
/// cluster has one.
MultiScaleTargets CoarseTargets(
    const MultiScaleTargets& fine_targets,
    const std::vector<CurvatureField>& fine_original,
    const std::vector<double>& fine_areas, const std::vector<int>& cluster,
    const std::vector<CurvatureField>& coarse_original);

/// The fine positions a coarse solution gives: the kept vertices move as
/// their coarse vertex moved, fixed and unreferenced vertices stay, and the
/// others take the harmonic interpolation of the displacement (uniform
/// weights over `topology`'s edges, the kept and fixed vertices as
/// boundary values); then ten rounds of averaging each free vertex's
/// displacement with its neighbours' take out the kinks the fill leaves
/// at the kept vertices. The fine mesh's detail rides along unchanged.
std::vector<double> CarryDown(const Mesh& fine, const MeshTopology& topology,
                              const DecimatedMesh& level,
                              const std::vector<double>& coarse_positions,
                              const std::vector<bool>& fixed);

class ShapeEnergy;

/// Pulls `positions` back towards `energy`'s mesh where they would not be
/// a valid start of its solve: around every face with a corner past its
/// sliver angle or of zero area, and every edge bent past its fold limit,
/// the free vertices' displacement is halved, until none is left (at worst
/// the mesh itself). A carried shape is smooth but not bound by the fine
/// mesh's walls. Returns how many vertices were pulled back.
int PullBackToValid(const ShapeEnergy& energy, const std::vector<bool>& fixed,
                    std::vector<double>& positions);

/// Smooths a carried shape (CarryDown's `positions` on `energy`'s mesh)
/// further where its σ under `energy` says the carry left noise at this
/// mesh's scale: more rounds of the same averaging of the free vertices'
/// displacement, doubling (10 more, 20, 40, … to 320 in all), keeping the
/// rounds whose shape has the highest σ (none if no more round raises
/// it). The coarser a level's cluster against this mesh's edges, the more
/// of the coarse solve's own noise the fill carries. Returns the rounds
/// added.
int SmoothCarriedShape(const ShapeEnergy& energy,
                       const std::vector<bool>& fixed,
                       std::vector<double>& positions);

/// The coarse-to-fine solve of `fine`'s mesh on `count` levels
/// (ReconstructionOptions::levels): each coarse level from the coarsest
/// up, each starting where the coarser one's solution, carried to it, puts
/// it; then the input from the finest coarse level's. Interrupted, the
/// levels left are only carried down.
ReconstructionResult SolveOnLevels(const ShapeEnergy& fine,
                                   const std::vector<bool>& fixed, int count,
                                   const ReconstructionOptions& options,
                                   SolveClock::time_point started);

}  // namespace cdsp

#endif  // CDSP_SOLVER_MULTILEVEL_H_
