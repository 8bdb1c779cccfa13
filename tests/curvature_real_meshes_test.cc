// Sanity of the curvature on real meshes, where no exact answer exists but
// geometry says what must hold.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cmath>

#include "cdsp/core/discrete_geometry.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/curvature/score.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_statistics.h"
#include "cdsp/openmesh/openmesh_conversion.h"
#include "cdsp/render/curvature_plots.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

std::vector<double> DihedralAngles(const Mesh& mesh,
                                   const MeshTopology& topology) {
  std::vector<double> beta(topology.num_edges(), 0);
  for (int e = 0; e < topology.num_edges(); ++e) {
    const TopologyEdge& edge = topology.edges[e];
    if (edge.is_boundary()) continue;
    EXPECT_TRUE(DihedralAngle(
        {mesh.vertex(edge.from), mesh.vertex(edge.to),
         mesh.vertex(edge.opposite0), mesh.vertex(edge.opposite1)},
        &beta[e]));
  }
  return beta;
}

TEST(CurvatureOnRealMeshes, FandiskPlanesAndSharpEdges) {
  const Mesh mesh = ReadMesh(testing::CgalMesh("fandisk.off"));
  const MeshTopology topology = BuildTopology(mesh);
  const CurvatureField field =
      ComputeCurvatureField(mesh, topology, BuildRegions(mesh, topology, 0));
  const std::vector<double> beta = DihedralAngles(mesh, topology);
  // A crease of angle β across a cell about one edge wide gives κ ~ β / ℓ.
  const double bend = 0.5 / ComputeMeshStatistics(mesh).edge_length_mean;
  int planar = 0, convex = 0, concave = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    double most = 0, least = 0;
    for (int k = topology.vertex_edge_offsets[v];
         k < topology.vertex_edge_offsets[v + 1]; ++k) {
      most = std::max(most, beta[topology.vertex_edges[k]]);
      least = std::min(least, beta[topology.vertex_edges[k]]);
    }
    if (most < 1e-9 && least > -1e-9) {  // inside a planar face of the part
      ++planar;
      EXPECT_NEAR(field.k1[v], 0, 1e-10) << v;
      EXPECT_NEAR(field.k2[v], 0, 1e-10) << v;
    }
    if (most > 1 && least > -0.01) {  // on a convex sharp edge
      ++convex;
      EXPECT_GT(field.k1[v], bend) << v;
    }
    if (least < -1 && most < 0.01) {  // on a concave sharp edge
      ++concave;
      EXPECT_LT(field.k2[v], -bend) << v;
    }
  }
  EXPECT_GT(planar, 1000);
  EXPECT_GT(convex, 100);
  EXPECT_GT(concave, 50);
}

TEST(CurvatureOnRealMeshes, Bunny00IntegralIdentityAndSign) {
  const Mesh mesh = ReadMesh(testing::CgalMesh("bunny00.off"));
  const MeshTopology topology = BuildTopology(mesh);
  const CurvatureField field =
      ComputeCurvatureField(mesh, topology, BuildRegions(mesh, topology, 0));
  // At the smallest scale every edge is split between its two endpoints'
  // cells, so Σ_v |B_v| trace K_v = Σ_e β_e |e| and Σ_v |B_v| = total area.
  const std::vector<double> beta = DihedralAngles(mesh, topology);
  double edges = 0, traces = 0, magnitude = 0, area = 0;
  for (int e = 0; e < topology.num_edges(); ++e) {
    const double term = beta[e] * (mesh.vertex(topology.edges[e].from) -
                                   mesh.vertex(topology.edges[e].to))
                                      .norm();
    edges += term;
    magnitude += std::abs(term);
  }
  std::vector<double> mean;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    area += field.area[v];
    mean.push_back(field.mean(v));
  }
  EXPECT_NEAR(area, ComputeMeshStatistics(mesh).total_area, 1e-12 * area);
  // The identity holds for the full trace (κ1 + κ2 + the small normal
  // eigenvalue), which the tensor gives.
  const RegionSet regions = BuildRegions(mesh, topology, 0);
  std::vector<const double*> positions;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    positions.clear();
    for (int k = 0; k < regions.num_dependencies(v); ++k)
      positions.push_back(&mesh.positions[3 * regions.dependencies_of(v)[k]]);
    CurvatureTensor tensor;
    ASSERT_EQ(EvaluateCurvatureTensor(topology, regions, v, positions.data(),
                                      &tensor),
              TensorStatus::kOk);
    traces += tensor.area * tensor.matrix.trace();
  }
  EXPECT_NEAR(traces, edges, 1e-9 * magnitude);
  // A closed, mostly convex shape with outward faces: convex is positive,
  // so the median mean curvature is, and so is Σ β |e| (2 ∫ H dA).
  EXPECT_GT(Percentile(mean, 50), 0);
  EXPECT_GT(edges, 0);
}

TEST(CurvatureOnRealMeshes, MultiScaleTargetsOnATerrain) {
  // Keep the fine curvature everywhere; set the coarse curvature of a disk
  // around the highest peak (the paper's Figure 6b). three_peaks is a
  // terrain with z up.
  const Mesh mesh = ReadMesh(testing::CgalMesh("three_peaks.off"));
  const MeshTopology topology = BuildTopology(mesh);
  const double rho = AverageOneRingRadius(mesh, topology);
  const CurvatureField fine =
      ComputeCurvatureField(mesh, topology, BuildRegions(mesh, topology, 0));
  const CurvatureField coarse = ComputeCurvatureField(
      mesh, topology, BuildRegions(mesh, topology, 4 * rho));
  int peak = 0;
  for (int v = 1; v < mesh.num_vertices(); ++v)
    if (mesh.vertex(v).z() > mesh.vertex(peak).z()) peak = v;
  const std::vector<bool> disk = SelectBall(mesh, mesh.vertex(peak), 20 * rho);
  MultiScaleTargets targets = {TargetsFromField(fine),
                               TargetsFromField(coarse, &disk)};
  SetCurvature(targets[1], 0);
  int in_disk = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_EQ(targets[0].mask[v], kTargetK1 | kTargetK2);
    EXPECT_EQ(targets[1].mask[v] != 0, bool(disk[v]));
    in_disk += disk[v];
  }
  EXPECT_GT(in_disk, 50);
  // Before any change: σ = 1 − 1 = 0 at the coarse scale, and the fine
  // scale, whose targets are its own curvatures, is undefined.
  const Score score =
      ComputeScore(targets, {fine, coarse}, {fine, coarse}, fine.area);
  EXPECT_FALSE(score.per_scale[0].defined());
  EXPECT_EQ(score.per_scale[1].sigma(), 0);
  EXPECT_EQ(score.overall.sigma(), 0);
}

TEST(CurvatureOnRealMeshes, PlotPlyOpensInOpenMeshWithColors) {
  // A common viewer library reads the plot cdsp_curvature writes (binary
  // PLY, double coordinates, uchar colors, extra double properties).
  const Mesh mesh = ReadMesh(testing::CgalMesh("cow.off"));
  const MeshTopology topology = BuildTopology(mesh);
  const CurvatureField field =
      ComputeCurvatureField(mesh, topology, BuildRegions(mesh, topology, 0));
  std::vector<double> mean(field.size());
  for (int v = 0; v < field.size(); ++v) mean[v] = field.mean(v);
  VertexAttributes attributes;
  attributes.colors = DivergingColors(mean, Percentile(mean, 95));
  attributes.scalars = {{"k1", field.k1}, {"k2", field.k2}};
  testing::ScratchFolder folder;
  WriteOptions binary;
  binary.binary = true;
  WriteMesh(folder.File("plot.ply"), mesh, binary, &attributes);
  OpenMeshTriangleMesh viewer;
  viewer.request_vertex_colors();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexColor;
  ASSERT_TRUE(
      OpenMesh::IO::read_mesh(viewer, folder.File("plot.ply"), options));
  ASSERT_TRUE(options.check(OpenMesh::IO::Options::VertexColor));
  ASSERT_EQ(viewer.n_vertices(), 2904u);
  for (int v = 0; v < mesh.num_vertices(); v += 97) {
    const auto color = viewer.color(OpenMesh::VertexHandle(v));
    EXPECT_EQ(color[0], attributes.colors[v][0]);
    EXPECT_EQ(color[1], attributes.colors[v][1]);
    EXPECT_EQ(color[2], attributes.colors[v][2]);
    EXPECT_NEAR(viewer.point(OpenMesh::VertexHandle(v))[0], mesh.vertex(v).x(),
                1e-6);
  }
}

}  // namespace
}  // namespace cdsp
