#include "cdsp/cgal/isotropic_remeshing.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/procedural_shapes.h"

namespace cdsp {
namespace {

// Splits every `every`-th face of `mesh` at a point of it a hair's breadth
// from its first edge: a cap (a corner near 180°) and two needles each, the
// slivers a scan leaves.
Mesh WithSlivers(Mesh mesh, int every) {
  const int faces = mesh.num_faces();
  for (int f = 0; f < faces; f += every) {
    const auto [a, b, c] = mesh.faces[f];
    const Eigen::Vector3d p = 0.499 * mesh.vertex(a) +
                              0.499 * mesh.vertex(b) + 0.002 * mesh.vertex(c);
    const int v = mesh.num_vertices();
    mesh.positions.insert(mesh.positions.end(), {p.x(), p.y(), p.z()});
    mesh.faces[f] = {a, b, v};
    mesh.faces.push_back({b, c, v});
    mesh.faces.push_back({c, a, v});
  }
  return mesh;
}

// Edges used by one face only.
std::vector<std::pair<int, int>> BorderEdges(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k)
      ++uses[std::minmax(f[k], f[(k + 1) % 3])];
  std::vector<std::pair<int, int>> border;
  for (const auto& [edge, count] : uses)
    if (count == 1) border.push_back(edge);
  return border;
}

TEST(IsotropicRemeshing, ASphereWithSliversBecomesWellShapedOnTheSameSurface) {
  const Mesh input = WithSlivers(Icosphere(3, 1).mesh, 7);
  ASSERT_LT(SmallestAngleDegrees(input), 1);
  const Mesh remeshed = RemeshIsotropic(input);
  EXPECT_GT(SmallestAngleDegrees(remeshed), 20);
  // On the input's surface: between the sphere and its chords.
  for (int v = 0; v < remeshed.num_vertices(); ++v) {
    EXPECT_LE(remeshed.vertex(v).norm(), 1 + 1e-9) << v;
    EXPECT_GT(remeshed.vertex(v).norm(), 0.98) << v;
  }
  // Still closed, still a sphere (V − E + F = 2), about as fine.
  EXPECT_TRUE(BorderEdges(remeshed).empty());
  const int edges = 3 * remeshed.num_faces() / 2;
  EXPECT_EQ(remeshed.num_vertices() - edges + remeshed.num_faces(), 2);
  EXPECT_GT(remeshed.num_vertices(), input.num_vertices() / 2);
  EXPECT_LT(remeshed.num_vertices(), 2 * input.num_vertices());
}

TEST(IsotropicRemeshing, BordersStayWhereTheyAreAndSmallHolesClose) {
  Mesh input = Hemisphere(12, 1).mesh;
  const double length = MeanEdgeLength(input);
  // A hole of one face near the pole: three edges around, under three
  // target lengths.
  input.faces.erase(input.faces.begin());
  const Mesh remeshed = RemeshIsotropic(input);
  const std::vector<std::pair<int, int>> border = BorderEdges(remeshed);
  ASSERT_FALSE(border.empty());
  std::set<int> border_vertices;
  for (const auto& [a, b] : border) border_vertices.insert({a, b});
  for (const int v : border_vertices)  // on the rim, z = 0
    EXPECT_NEAR(remeshed.vertex(v).z(), 0, 1e-9 * length) << v;
  EXPECT_GT(SmallestAngleDegrees(remeshed), 20);
}

TEST(IsotropicRemeshing, RefusesWhatItCannotRemesh) {
  Mesh fin = Icosphere(1, 1).mesh;
  // A third face on the first face's first edge: a non-manifold edge.
  const auto [a, b, c] = fin.faces[0];
  fin.positions.insert(fin.positions.end(), {0, 0, 3});
  fin.faces.push_back({a, b, fin.num_vertices() - 1});
  (void)c;
  try {
    RemeshIsotropic(fin);
    ADD_FAILURE() << "a non-manifold edge was remeshed";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold"), std::string::npos)
        << e.what();
  }
  const Mesh sphere = Icosphere(1, 1).mesh;
  RemeshOptions bad;
  bad.edge_length = -1;
  EXPECT_THROW(RemeshIsotropic(sphere, bad), InvalidInputError);
  bad = {};
  bad.iterations = 0;
  EXPECT_THROW(RemeshIsotropic(sphere, bad), InvalidInputError);
  bad = {};
  bad.feature_angle_degrees = 0;
  EXPECT_THROW(RemeshIsotropic(sphere, bad), InvalidInputError);
  EXPECT_THROW(RemeshIsotropic(Mesh{}), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
