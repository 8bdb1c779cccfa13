// Accuracy of the curvature estimate on shapes with exact curvatures, at
// three resolutions and three scales: the tables of
// docs/curvature-accuracy.md.
//
//   build/benchmarks/curvature_accuracy
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/io/mesh_io.h"

namespace cdsp {
namespace {

struct Errors {
  double max1 = 0, rms1 = 0, max2 = 0, rms2 = 0, min_k1 = 1e300,
         max_k1 = -1e300;
  int vertices = 0;
};

// Errors over the vertices `keep` accepts (regions clipped by a boundary
// measure something else).
template <typename Keep>
Errors Measure(const ShapeWithCurvature& shape, double radius, Keep keep,
               PrincipalRule rule = PrincipalRule::kTangentPlane) {
  const MeshTopology topology = BuildTopology(shape.mesh);
  const CurvatureField field = ComputeCurvatureField(
      shape.mesh, topology, BuildRegions(shape.mesh, topology, radius), rule);
  Errors e;
  for (int v = 0; v < field.size(); ++v) {
    if (!keep(shape.mesh.vertex(v), radius)) continue;
    const double d1 = std::abs(field.k1[v] - shape.k1[v]);
    const double d2 = std::abs(field.k2[v] - shape.k2[v]);
    e.max1 = std::max(e.max1, d1);
    e.max2 = std::max(e.max2, d2);
    e.rms1 += d1 * d1;
    e.rms2 += d2 * d2;
    e.min_k1 = std::min(e.min_k1, field.k1[v]);
    e.max_k1 = std::max(e.max_k1, field.k1[v]);
    ++e.vertices;
  }
  e.rms1 = std::sqrt(e.rms1 / e.vertices);
  e.rms2 = std::sqrt(e.rms2 / e.vertices);
  return e;
}

template <typename Make, typename Keep>
void Table(const char* title, const std::vector<std::string>& resolutions,
           Make make, Keep keep) {
  std::printf("\n### %s\n\n", title);
  std::printf(
      "| mesh | vertices | scale | κ1 max | κ1 RMS | κ2 max | κ2 RMS |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t r = 0; r < resolutions.size(); ++r) {
    const ShapeWithCurvature shape = make(static_cast<int>(r));
    const MeshTopology topology = BuildTopology(shape.mesh);
    const double one_ring = AverageOneRingRadius(shape.mesh, topology);
    for (double scale : {0.0, 2.0, 4.0}) {
      const Errors e = Measure(shape, scale * one_ring, keep);
      std::printf("| %s | %d | %g ρ̄ | %.2e | %.2e | %.2e | %.2e |\n",
                  resolutions[r].c_str(), shape.mesh.num_vertices(), scale,
                  e.max1, e.rms1, e.max2, e.rms2);
    }
  }
}

// How many of the vertices `keep` accepts have the paper's rule drop
// another eigenvalue of K than the one whose eigenvector is the normal's.
template <typename Keep>
int Disagreements(const ShapeWithCurvature& shape, Keep keep) {
  const MeshTopology topology = BuildTopology(shape.mesh);
  const RegionSet regions = BuildRegions(shape.mesh, topology, 0);
  const CurvatureField ours = ComputeCurvatureField(
      shape.mesh, topology, regions, PrincipalRule::kNormalEigenvector);
  const CurvatureField paper = ComputeCurvatureField(
      shape.mesh, topology, regions, PrincipalRule::kSmallestEigenvalue);
  int count = 0;
  for (int v = 0; v < ours.size(); ++v) {
    const double scale = std::abs(ours.k1[v]) + std::abs(ours.k2[v]) + 1e-300;
    count += keep(shape.mesh.vertex(v), 0.0) &&
             std::abs(ours.k1[v] - paper.k1[v]) +
                     std::abs(ours.k2[v] - paper.k2[v]) >
                 1e-12 * scale;
  }
  return count;
}

// The three rules of DecomposeCurvatureTensor side by side on coarse
// meshes, where the tensor's normal eigenvalue is far from zero and the
// rules disagree.
void RulesTable() {
  struct Case {
    const char* name;
    ShapeWithCurvature shape;
    double keep_within;  // height fields: leave out the border's regions
  };
  const HeightFunction saddle = SumOf({GaussianBump(0.6, 0.35, {-0.45, 0}),
                                       GaussianBump(0.6, 0.35, {0.45, 0}),
                                       GaussianBump(-0.5, 0.35, {0, -0.45}),
                                       GaussianBump(-0.5, 0.35, {0, 0.45})});
  const std::vector<Case> cases = {
      {"icosphere 1", Icosphere(1, 1), 1e9},
      {"icosphere 2", Icosphere(2, 1), 1e9},
      {"ellipsoid 1 × 0.7 × 0.4, 162", Ellipsoid(2, 1, 0.7, 0.4), 1e9},
      {"ellipsoid 1 × 0.7 × 0.4, 642", Ellipsoid(3, 1, 0.7, 0.4), 1e9},
      {"torus 24 × 8", Torus(3, 1, 24, 8), 1e9},
      {"torus 36 × 12", Torus(3, 1, 36, 12), 1e9},
      {"bump, grid 12", HeightField(GaussianBump(0.5, 0.4), 1, 12), 0.75},
      {"bump, grid 24", HeightField(GaussianBump(0.5, 0.4), 1, 24), 0.8},
      {"saddle, grid 16", HeightField(saddle, 1, 16), 0.75},
      {"saddle, grid 32", HeightField(saddle, 1, 32), 0.8},
      {"mountains, grid 32", HeightField(MountainRange(), 1, 32), 0.8},
  };
  const PrincipalRule rules[3] = {PrincipalRule::kTangentPlane,
                                  PrincipalRule::kNormalEigenvector,
                                  PrincipalRule::kSmallestEigenvalue};
  std::printf(
      "\n### The three eigenvalue rules at the smallest scale (RMS | max of "
      "|Δκ1|, |Δκ2|)\n\n");
  std::printf(
      "| mesh | vertices | tangent_plane RMS | max | normal_eigenvector RMS | "
      "max |"
      " smallest_eigenvalue RMS | max | vertices where the paper's rule drops "
      "another eigenvalue than the normal's |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Case& c : cases) {
    auto keep = [&](const Eigen::Vector3d& p, double) {
      return std::abs(p.x()) < c.keep_within && std::abs(p.y()) < c.keep_within;
    };
    std::printf("| %s | %d", c.name, c.shape.mesh.num_vertices());
    for (PrincipalRule rule : rules) {
      const Errors e = Measure(c.shape, 0, keep, rule);
      std::printf(" | %.3f | %.3f", std::hypot(e.rms1, e.rms2) / std::sqrt(2.0),
                  std::max(e.max1, e.max2));
    }
    std::printf(" | %d |\n", Disagreements(c.shape, keep));
  }
}

// Real meshes have no exact answer, but show how often the rules part.
void RealMeshRules() {
  std::printf(
      "\n### Where the paper's rule drops another eigenvalue than the "
      "normal's, on libcgal-demo meshes\n\n| mesh | vertices | such vertices "
      "| share |\n|---|---:|---:|---:|\n");
  for (const char* name : {"elephant", "cow", "bunny00", "fandisk",
                           "mannequin-devil", "ChineseDragon-10kv", "man"}) {
    const std::string path = std::string(CDSP_CGAL_MESH_DIR) + "/" + name + ".off";
    ShapeWithCurvature shape;
    try {
      shape.mesh = ReadMesh(path);
    } catch (const Error& error) {
      std::printf("| %s | %s | | |\n", name, error.what());
      continue;
    }
    const int count = Disagreements(
        shape, [](const Eigen::Vector3d&, double) { return true; });
    std::printf("| %s | %d | %d | %.1f%% |\n", name, shape.mesh.num_vertices(),
                count, 100.0 * count / shape.mesh.num_vertices());
  }
}

void Run() {
  RulesTable();
  RealMeshRules();
  auto everywhere = [](const Eigen::Vector3d&, double) { return true; };
  Table(
      "Sphere, radius 1 (κ1 = κ2 = 1)",
      {"icosphere 3", "icosphere 4", "icosphere 5"},
      [](int r) { return Icosphere(3 + r, 1); }, everywhere);
  const int torus_sizes[3][2] = {{60, 20}, {120, 40}, {240, 80}};
  Table(
      "Torus R = 3, r = 1 (κ1 = 1, κ2 = cos v / (3 + cos v))",
      {"60 × 20", "120 × 40", "240 × 80"},
      [&](int r) { return Torus(3, 1, torus_sizes[r][0], torus_sizes[r][1]); },
      everywhere);
  // Height 4, open ends: leave out vertices whose regions reach an end.
  Table(
      "Open cylinder r = 1, height 4 (κ1 = 1, κ2 = 0); vertices whose regions "
      "reach an end left out",
      {"30 × 20", "60 × 40", "120 × 80"},
      [](int r) { return OpenCylinder(1, 4, 30 << r, 20 << r); },
      [](const Eigen::Vector3d& p, double radius) {
        return std::abs(p.z()) < 2 - radius - 0.25;
      });

  std::printf("\n### Torus R = 3, r = 1 at an absolute radius of 0.5\n\n");
  std::printf("| mesh | vertices | κ1 min | κ1 max |\n|---|---:|---:|---:|\n");
  for (const auto& size : torus_sizes) {
    const ShapeWithCurvature torus = Torus(3, 1, size[0], size[1]);
    const Errors e = Measure(torus, 0.5, everywhere);
    std::printf("| %d × %d | %d | %.4f | %.4f |\n", size[0], size[1],
                torus.mesh.num_vertices(), e.min_k1, e.max_k1);
  }
}

}  // namespace
}  // namespace cdsp

int main() {
  cdsp::Run();
  return 0;
}
