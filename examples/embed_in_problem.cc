// embed_in_problem: cdsp's energy inside a Ceres problem of one's own.
//
//   embed_in_problem MESH [OUTPUT]
//
// The problem below belongs to the program: its own position buffer, its
// own residual (the highest vertex pulled up by a tenth of the bounding
// box's diagonal, with the lowest tenth of the vertices held fixed), and its
// own solver settings. cdsp contributes the curvature, metric and
// displacement terms for "all curvatures × 0.8", and σ says how well those
// targets were met next to the pull.
#include <cdsp/io/io_errors.h>
#include <cdsp/io/mesh_io.h>
#include <cdsp/io/mesh_statistics.h>
#include <cdsp/solver/shape_energy.h>
#include <ceres/ceres.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace {

// The program's own term: ‖p − goal‖, weighted.
struct PullToPoint {
  PullToPoint(const Eigen::Vector3d& goal, double weight)
      : goal(goal), weight(weight) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    for (int i = 0; i < 3; ++i) residual[i] = weight * (p[i] - goal[i]);
    return true;
  }
  Eigen::Vector3d goal;
  double weight;
};

int Run(const char* input, const char* output) {
  const cdsp::Mesh mesh = cdsp::ReadMesh(input);
  const int n = mesh.num_vertices();

  // Targets: the mesh's own curvatures at the smallest scale, scaled.
  cdsp::TargetField targets = cdsp::MeshCurvatureTargets(mesh);
  cdsp::ScaleCurvature(targets, 0.8);
  const cdsp::ShapeEnergy energy(mesh, {targets});

  // The program's buffer: cdsp's blocks are positions + 3v.
  std::vector<double> positions = mesh.positions;
  ceres::Problem problem;
  const cdsp::EnergyBlocks blocks = energy.AddTo(problem, positions.data());

  // Its own residual, on the same blocks.
  std::vector<int> by_height(n);
  for (int v = 0; v < n; ++v) by_height[v] = v;
  std::sort(by_height.begin(), by_height.end(), [&](int a, int b) {
    return mesh.positions[3 * a + 1] < mesh.positions[3 * b + 1];
  });
  const int top = by_height.back();
  const double diagonal =
      cdsp::ComputeMeshStatistics(mesh).bounding_box_diagonal;
  const Eigen::Vector3d goal =
      mesh.vertex(top) + Eigen::Vector3d(0, 0.1 * diagonal, 0);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PullToPoint, 3, 3>(
                               new PullToPoint(goal, 10.0)),
                           nullptr, &positions[3 * top]);
  for (int k = 0; k < n / 10; ++k)
    if (energy.referenced()[by_height[k]])
      problem.SetParameterBlockConstant(&positions[3 * by_height[k]]);

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 30;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  const double distance =
      (Eigen::Map<const Eigen::Vector3d>(&positions[3 * top]) - goal).norm();
  std::printf(
      "%d vertices, %zu curvature + %zu metric + %zu displacement blocks and 1 "
      "of our own\n",
      n, blocks.Of("curvature").size(), blocks.Of("metric").size(),
      blocks.Of("displacement").size());
  std::printf(
      "%s after %d iterations: curvature cost %.4g, pulled vertex %.4g from "
      "its goal (was %.4g)\n",
      summary.IsSolutionUsable() ? "solved" : "failed",
      static_cast<int>(summary.iterations.size()) - 1,
      cdsp::BlocksCost(problem, blocks.Of("curvature")), distance,
      (mesh.vertex(top) - goal).norm());
  std::printf("sigma %.4f\n",
              energy.Evaluate(positions.data()).overall.sigma());
  if (output != nullptr) {
    cdsp::Mesh result = mesh;
    result.positions = positions;
    cdsp::WriteMesh(output, result);
  }
  return summary.IsSolutionUsable() ? 0 : 5;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: embed_in_problem MESH [OUTPUT]\n");
    return 1;
  }
  try {
    return Run(argv[1], argc == 3 ? argv[2] : nullptr);
  } catch (const cdsp::MeshParseError& e) {  // not a mesh file
    std::fprintf(stderr, "embed_in_problem: error: %s\n", e.what());
    return 2;
  } catch (const cdsp::IoError& e) {  // unreadable or unwritable file
    std::fprintf(stderr, "embed_in_problem: error: %s\n", e.what());
    return 3;
  } catch (const cdsp::Error& e) {  // invalid mesh
    std::fprintf(stderr, "embed_in_problem: error: %s\n", e.what());
    return 2;
  }
}
