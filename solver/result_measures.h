#ifndef CDSP_SOLVER_RESULT_MEASURES_H_
#define CDSP_SOLVER_RESULT_MEASURES_H_

// What the report says of a result's shape against the input (internal to
// the solver): folded and degenerate faces, angles, slivers, displacement
// and the shape sanity.

#include "cdsp/core/mesh.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/shape_energy.h"
#include "cdsp/solver/solve_setup.h"

namespace cdsp {

/// Faces folded over more than half of their edge neighbours (their
/// normals further apart than the fold guard allows), and faces of
/// (numerically) zero area.
void CountBadFaces(const ShapeEnergy& energy, const Mesh& after, int* folded,
                   int* degenerate);

/// Angles, slivers, displacement and shape sanity of the result against the
/// input.
void MeasureShape(const ShapeEnergy& energy, const Mesh& result,
                  const FreeVertices& free, const ShapeSanityMeter& meter,
                  ReconstructionReport& report);

}  // namespace cdsp

#endif  // CDSP_SOLVER_RESULT_MEASURES_H_
