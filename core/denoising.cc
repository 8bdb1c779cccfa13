#include "cdsp/core/denoising.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/statistics.h"

namespace cdsp {
namespace {

// One umbrella step: every interior vertex moves by factor × (mean of its
// neighbors − itself), all from the same old positions.
void UmbrellaStep(const MeshTopology& topology, double factor, Mesh& mesh) {
  const std::vector<double> old = mesh.positions;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const int begin = topology.vertex_edge_offsets[v],
              end = topology.vertex_edge_offsets[v + 1];
    if (topology.boundary_vertex[v] || begin == end) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i = begin; i < end; ++i) {
      const int w = topology.Neighbor(topology.vertex_edges[i], v);
      mean += Eigen::Vector3d(old[3 * w], old[3 * w + 1], old[3 * w + 2]);
    }
    mean /= end - begin;
    for (int k = 0; k < 3; ++k)
      mesh.positions[3 * v + k] =
          old[3 * v + k] + factor * (mean[k] - old[3 * v + k]);
  }
}

}  // namespace

Mesh AddNormalNoise(const Mesh& mesh,
                    const std::vector<Eigen::Vector3d>& normals, double sigma,
                    std::uint64_t seed) {
  if (static_cast<int>(normals.size()) != mesh.num_vertices())
    throw InvalidInputError("noise: one normal per vertex expected");
  // std::mt19937_64's output is fixed by the standard; the distributions are
  // not, so the uniform and Gaussian (Box-Muller) are done here.
  std::mt19937_64 bits(seed);
  auto uniform = [&bits] {
    return (static_cast<double>(bits() >> 11) + 0.5) * 0x1.0p-53;
  };
  Mesh noisy = mesh;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double gaussian =
        std::sqrt(-2 * std::log(uniform())) * std::cos(2 * kPi * uniform());
    for (int k = 0; k < 3; ++k)
      noisy.positions[3 * v + k] += sigma * gaussian * normals[v][k];
  }
  return noisy;
}

Mesh TaubinSmoothing(const Mesh& mesh, const MeshTopology& topology, int steps,
                     double lambda, double mu) {
  Mesh smooth = mesh;
  for (int step = 0; step < steps; ++step) {
    UmbrellaStep(topology, lambda, smooth);
    UmbrellaStep(topology, mu, smooth);
  }
  return smooth;
}

ShapeError CompareToReference(const Mesh& mesh, const Mesh& reference) {
  if (mesh.num_vertices() != reference.num_vertices() ||
      mesh.faces != reference.faces)
    throw InvalidInputError(
        "compare: the meshes must have the same vertices and faces");
  ShapeError error;
  double sum = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    sum += (mesh.vertex(v) - reference.vertex(v)).squaredNorm();
  error.rms_distance =
      mesh.num_vertices() > 0 ? std::sqrt(sum / mesh.num_vertices()) : 0;
  std::vector<double> angles;
  for (int f = 0; f < mesh.num_faces(); ++f)
    angles.push_back(
        AngleBetween(FaceAreaVector(mesh, f), FaceAreaVector(reference, f)) *
        kDegreesPerRadian);
  if (angles.empty()) return error;
  double total = 0;
  for (double angle : angles) total += angle;
  error.mean_normal_degrees = total / angles.size();
  error.p95_normal_degrees = Percentile(angles, 95);
  return error;
}

}  // namespace cdsp
