#ifndef CDSP_OPENMESH_OPENMESH_SMOOTHING_H_
#define CDSP_OPENMESH_OPENMESH_SMOOTHING_H_

// OpenMesh's own smoother, the baseline a user of OpenMesh already has
// (the paper's Figure 8 compares against it).

#include "cdsp/core/mesh.h"

namespace cdsp {

/// OpenMesh's isotropic Laplacian smoother (JacobiLaplaceSmootherT, uniform
/// weights, tangential and normal, C0), `steps` iterations.
Mesh OpenMeshLaplaceSmoothing(const Mesh& mesh, int steps);

}  // namespace cdsp

#endif  // CDSP_OPENMESH_OPENMESH_SMOOTHING_H_
