// The denoising comparison's pieces (Figure 8 of the paper): noise, the two
// position-domain smoothers and the error measures, on shapes whose answer
// is known.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "cdsp/core/denoising.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/openmesh/openmesh_smoothing.h"

namespace cdsp::program {
namespace {

// The unit sphere's outward normals are its positions.
std::vector<Eigen::Vector3d> SphereNormals(const Mesh& sphere) {
  std::vector<Eigen::Vector3d> normals;
  for (int v = 0; v < sphere.num_vertices(); ++v)
    normals.push_back(sphere.vertex(v).normalized());
  return normals;
}

double MeanRadius(const Mesh& mesh) {
  double sum = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) sum += mesh.vertex(v).norm();
  return sum / mesh.num_vertices();
}

TEST(AddNormalNoise, IsGaussianAlongTheNormalsAndRepeatable) {
  const Mesh sphere = Icosphere(5, 1).mesh;  // 10,242 vertices
  const Mesh noisy = AddNormalNoise(sphere, SphereNormals(sphere), 0.01, 7);
  double sum = 0, squares = 0, sideways = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const Eigen::Vector3d move = noisy.vertex(v) - sphere.vertex(v);
    const double along = move.dot(sphere.vertex(v).normalized());
    sum += along;
    squares += along * along;
    sideways = std::max(sideways,
                        (move - along * sphere.vertex(v).normalized()).norm());
  }
  const int n = sphere.num_vertices();
  EXPECT_NEAR(sum / n, 0, 4 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(squares / n), 0.01, 0.0005);
  EXPECT_LT(sideways, 1e-15);
  EXPECT_EQ(AddNormalNoise(sphere, SphereNormals(sphere), 0.01, 7).positions,
            noisy.positions);
  EXPECT_NE(AddNormalNoise(sphere, SphereNormals(sphere), 0.01, 8).positions,
            noisy.positions);
  EXPECT_THROW(AddNormalNoise(sphere, {}, 0.01, 7), InvalidInputError);
}

TEST(CompareToReference, MeasuresDistanceAndNormalTurn) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  ShapeError same = CompareToReference(sphere, sphere);
  EXPECT_EQ(same.rms_distance, 0);
  EXPECT_EQ(same.mean_normal_degrees, 0);

  Mesh moved = sphere;  // shifted by (0.3, 0.4, 0): distance 0.5, no turn
  for (int v = 0; v < moved.num_vertices(); ++v) {
    moved.positions[3 * v] += 0.3;
    moved.positions[3 * v + 1] += 0.4;
  }
  const ShapeError shift = CompareToReference(moved, sphere);
  EXPECT_NEAR(shift.rms_distance, 0.5, 1e-12);
  EXPECT_NEAR(shift.p95_normal_degrees, 0, 1e-5);

  // A flat square turned by 10° about x: every face normal turns by 10°.
  const Mesh flat = HeightField(GaussianBump(0, 1), 1, 8).mesh;
  Mesh turned = flat;
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX())
          .toRotationMatrix();
  for (int v = 0; v < turned.num_vertices(); ++v) {
    const Eigen::Vector3d p = turn * flat.vertex(v);
    for (int k = 0; k < 3; ++k) turned.positions[3 * v + k] = p[k];
  }
  const ShapeError rotation = CompareToReference(turned, flat);
  EXPECT_NEAR(rotation.mean_normal_degrees, 10, 1e-9);
  EXPECT_NEAR(rotation.p95_normal_degrees, 10, 1e-9);

  EXPECT_THROW(CompareToReference(Icosphere(2, 1).mesh, sphere),
               InvalidInputError);
}

TEST(Smoothers, RemoveNoiseAndOnlyLaplaceShrinks) {
  const Mesh sphere = Icosphere(4, 1).mesh;
  const Mesh noisy = AddNormalNoise(sphere, SphereNormals(sphere), 0.02, 1);
  const Mesh laplace = OpenMeshLaplaceSmoothing(noisy, 10);
  const Mesh taubin = TaubinSmoothing(noisy, BuildTopology(noisy), 10);
  const double noise_error =
      CompareToReference(noisy, sphere).mean_normal_degrees;
  EXPECT_LT(CompareToReference(laplace, sphere).mean_normal_degrees,
            noise_error / 2);
  EXPECT_LT(CompareToReference(taubin, sphere).mean_normal_degrees,
            noise_error / 2);
  // Laplacian smoothing pulls a sphere inward; Taubin's μ step undoes it.
  const double laplace_shrink = 1 - MeanRadius(laplace),
               taubin_shrink = std::abs(1 - MeanRadius(taubin));
  EXPECT_GT(laplace_shrink, 0.005);
  EXPECT_LT(taubin_shrink, laplace_shrink / 5);
}

TEST(Smoothers, TaubinKeepsTheBoundary) {
  const Mesh cap = HeightField(GaussianBump(0.5, 0.4), 1, 16).mesh;
  const MeshTopology topology = BuildTopology(cap);
  const Mesh smooth = TaubinSmoothing(cap, topology, 5);
  int moved_inside = 0;
  for (int v = 0; v < cap.num_vertices(); ++v) {
    if (topology.boundary_vertex[v])
      EXPECT_EQ(smooth.vertex(v), cap.vertex(v));
    else
      moved_inside += smooth.vertex(v) != cap.vertex(v);
  }
  EXPECT_GT(moved_inside, 0);
}

}  // namespace
}  // namespace cdsp::program
