#ifndef CDSP_CORE_DENOISING_H_
#define CDSP_CORE_DENOISING_H_

// The pieces of a denoising comparison (the paper's Figure 8) that need
// nothing but the mesh: noise along the normals, Taubin's smoothing, and
// the errors of a result against the clean mesh. OpenMesh's Laplacian
// smoother is in openmesh/openmesh_smoothing.h.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/core/mesh_topology.h"

namespace cdsp {

/// `mesh` with every vertex moved along its unit normal by Gaussian noise of
/// standard deviation `sigma`. The same seed gives the same noise on every
/// platform (the generator and the Gaussian are this project's own).
Mesh AddNormalNoise(const Mesh& mesh,
                    const std::vector<Eigen::Vector3d>& normals, double sigma,
                    std::uint64_t seed);

/// Taubin's λ|μ smoothing (a low-pass filter that does not shrink):
/// `steps` times, a uniform umbrella step with factor `lambda`, then one
/// with `mu` (negative, |mu| a little above lambda). Boundary vertices stay.
Mesh TaubinSmoothing(const Mesh& mesh, const MeshTopology& topology, int steps,
                     double lambda = 0.5, double mu = -0.53);

/// A result against the clean mesh with the same vertices and faces.
struct ShapeError {
  double rms_distance = 0;         ///< of corresponding vertices
  double mean_normal_degrees = 0;  ///< angle between corresponding face normals
  double p95_normal_degrees = 0;   ///< its 95th percentile
};
ShapeError CompareToReference(const Mesh& mesh, const Mesh& reference);

}  // namespace cdsp

#endif  // CDSP_CORE_DENOISING_H_
