#include "cdsp/solver/remesh_choice.h"

#include <gtest/gtest.h>

#include "cdsp/core/procedural_shapes.h"

namespace cdsp {
namespace {

TEST(RemeshChoice, OnlyAPoorMeshThatStalledIsRemeshed) {
  const Mesh good = Icosphere(2, 1).mesh;
  Mesh poor = good;  // a cap: a vertex a hair off the first face's edge
  const auto [a, b, c] = poor.faces[0];
  const Eigen::Vector3d p = 0.5 * poor.vertex(a) + 0.4999 * poor.vertex(b) +
                            0.0001 * poor.vertex(c);
  poor.positions.insert(poor.positions.end(), {p.x(), p.y(), p.z()});
  const int v = poor.num_vertices() - 1;
  poor.faces[0] = {a, b, v};
  poor.faces.push_back({b, c, v});
  poor.faces.push_back({c, a, v});

  ReconstructionReport fine, stalled, frayed;
  fine.sigma = 0.95;
  stalled.sigma = 0.1;
  stalled.stalled_by_triangles = true;
  frayed.sigma = 0.95;
  frayed.new_crease_share = 2 * kCreaseShareLimit;
  EXPECT_FALSE(WorthRemeshing(poor, fine));
  EXPECT_TRUE(WorthRemeshing(poor, stalled));
  // A frayed result is not (see WorthRemeshing), nor are well-shaped
  // triangles that stall: they stall remeshed too.
  EXPECT_FALSE(WorthRemeshing(poor, frayed));
  EXPECT_FALSE(WorthRemeshing(good, stalled));
}

TEST(RemeshChoice, TheCopyIsKeptWhenItMeetsTheTargetsAsWellAndDoesNotFray) {
  ReconstructionReport first, copy;
  first.sigma = 0.6;
  copy.sigma = 0.95;
  EXPECT_TRUE(KeepRemeshed(first, copy));
  copy.sigma = 0.58;
  EXPECT_FALSE(KeepRemeshed(first, copy));
  // A few flagged vertices on a copy that does not fray: kept, even over a
  // stalled first result that barely moved.
  copy.sigma = 0.95;
  copy.flagged_vertices = {1, 2, 3};
  EXPECT_TRUE(KeepRemeshed(first, copy));
  // A copy that frays and is flagged more is no better, whatever σ.
  copy.new_crease_share = 2 * kCreaseShareLimit;
  first.flagged_vertices = {4};
  EXPECT_FALSE(KeepRemeshed(first, copy));
  first.flagged_vertices = {4, 5, 6, 7};
  EXPECT_TRUE(KeepRemeshed(first, copy));
}

}  // namespace
}  // namespace cdsp
