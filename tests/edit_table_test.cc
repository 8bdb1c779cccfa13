#include "cdsp/curvature/edit_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

struct Sphere {
  ShapeWithCurvature shape = Icosphere(2, 1);
  MeshTopology topology = BuildTopology(shape.mesh);
  double one_ring = AverageOneRingRadius(shape.mesh, topology);
  CurvatureField field = ComputeCurvatureField(
      shape.mesh, topology, BuildRegions(shape.mesh, topology, 0));
  EditContext context() const { return {shape.mesh, topology, one_ring}; }
};

EditRequest Request(const std::string& name,
                    std::map<std::string, double> values = {}) {
  EditRequest request;
  request.name = name;
  request.values = std::move(values);
  return request;
}

std::string MessageOf(const EditRequest& request) {
  try {
    CheckEditRequest(request);
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "";
}

TEST(EditTable, EveryParameterBelongsToAnEditAndEveryEditsParameterExists) {
  for (const EditParameter& p : EditParameters()) {
    int users = 0;
    for (const EditDefinition& edit : EditDefinitions())
      users +=
          std::count(edit.parameters.begin(), edit.parameters.end(), p.name);
    EXPECT_GT(users, 0) << p.name;
    EXPECT_EQ(FindEditParameter(p.name), &p);
  }
  for (const EditDefinition& edit : EditDefinitions()) {
    EXPECT_EQ(&FindEdit(edit.name), &edit);
    for (const std::string& name : edit.parameters)
      EXPECT_NE(FindEditParameter(name), nullptr) << edit.name << " " << name;
    // Defaults pass the table's own checks.
    EditRequest request = Request(edit.name);
    for (const std::string& name : edit.parameters)
      request.values[name] = FindEditParameter(name)->default_value;
    EXPECT_EQ(MessageOf(request), "") << edit.name;
  }
}

TEST(EditTable, ByNameEqualsTheEditFunctions) {
  const Sphere s;
  const TargetField start = TargetsFromField(s.field);
  struct Case {
    EditRequest request;
    void (*direct)(TargetField&, const Sphere&);
  };
  const Case cases[] = {
      {Request("scale", {{"factor", -3}}),
       [](TargetField& t, const Sphere&) { ScaleCurvature(t, -3); }},
      {Request("set", {{"value", 2.5}}),
       [](TargetField& t, const Sphere&) { SetCurvature(t, 2.5); }},
      {Request("negate"),
       [](TargetField& t, const Sphere&) { NegateCurvature(t); }},
      {Request("clamp", {{"max", 0.9}}),
       [](TargetField& t, const Sphere&) {
         ClampCurvature(t, -std::numeric_limits<double>::infinity(), 0.9);
       }},
      {Request("enhance"),
       [](TargetField& t, const Sphere&) { EnhanceFeatures(t, 0.5); }},
      {Request("laplacian", {{"filter_iterations", 3}}),
       [](TargetField& t, const Sphere& s) {
         LaplacianSmoothing(t, s.topology, 3);
       }},
      {Request("cross_scale"),
       [](TargetField& t, const Sphere& s) {
         SetFromField(
             t, ComputeCurvatureField(
                    s.shape.mesh, s.topology,
                    BuildRegions(s.shape.mesh, s.topology, 4 * s.one_ring)));
       }},
      {Request("bilateral", {{"range_sigma", 0.3}}),
       [](TargetField& t, const Sphere& s) {
         BilateralFilter(t, s.shape.mesh,
                         BuildRegions(s.shape.mesh, s.topology, 4 * s.one_ring),
                         {2 * s.one_ring, 0.3, 10});
       }},
      {Request("tensor_bilateral", {{"range_sigma", 0.3}}),
       [](TargetField& t, const Sphere& s) {
         TensorBilateralFilter(
             t, s.field, s.shape.mesh,
             BuildRegions(s.shape.mesh, s.topology, 4 * s.one_ring),
             {2 * s.one_ring, 0.3, 10});
       }},
  };
  for (const Case& c : cases) {
    TargetField by_name = start, direct = start;
    ApplyEdit(c.request, s.context(), by_name);
    c.direct(direct, s);
    EXPECT_EQ(by_name.k1, direct.k1) << c.request.name;
    EXPECT_EQ(by_name.k2, direct.k2) << c.request.name;
  }
}

TEST(EditTable, WhichAndSelectionReachTheEdit) {
  const Sphere s;
  EditRequest request = Request("set", {{"value", 7}});
  request.which = Which::kK2;
  request.selection.assign(s.shape.mesh.num_vertices(), false);
  request.selection[5] = true;
  TargetField t = TargetsFromField(s.field);
  ApplyEdit(request, s.context(), t);
  for (int v = 0; v < t.size(); ++v) {
    // κ̂2 → 7 exceeds κ̂1 ≈ 1 at vertex 5, so the pair swaps there.
    EXPECT_EQ(t.k1[v], v == 5 ? 7 : s.field.k1[v]) << v;
    EXPECT_EQ(t.k2[v], v == 5 ? s.field.k1[v] : s.field.k2[v]) << v;
  }
}

TEST(EditTable, TheContextsReachBuildsTheCoarseRegions) {
  // A torus whose tube (radius 0.3) is thinner than cross_scale's coarse
  // regions (0.7). κ2 = cos v / (3 + 0.3 cos v) around the tube: 0.30 on the
  // outer equator. In space a region there wraps the whole tube, where κ2
  // averages out; along the surface it keeps to the outer side (±134°,
  // where the mean of cos v is 0.32).
  const int around = 96, tube = 24;
  const Mesh torus = Torus(3, 0.3, around, tube).mesh;
  const MeshTopology topology = BuildTopology(torus);
  const double one_ring = AverageOneRingRadius(torus, topology);
  const EditRequest request =
      Request("cross_scale", {{"coarse_scale", 0.7 / one_ring}});
  double outer_k2[2] = {0, 0};  // the mean over the outer equator
  for (const RegionReach reach :
       {RegionReach::kEuclidean, RegionReach::kGeodesic}) {
    TargetField t = MeshCurvatureTargets(torus);
    ApplyEdit(request,
              {torus, topology, one_ring, PrincipalRule::kTangentPlane, reach},
              t);
    for (int i = 0; i < around; ++i)
      outer_k2[reach == RegionReach::kGeodesic] += t.k2[i * tube] / around;
  }
  EXPECT_LT(std::abs(outer_k2[0]), 0.06);  // measured 0.046
  EXPECT_GT(outer_k2[1], 0.09);            // measured 0.113
}

// The table's edit names, in its order, joined by `separator` (and `last`
// before the last one).
std::string EditNames(const std::string& separator, const std::string& last) {
  std::string names;
  const std::vector<EditDefinition>& edits = EditDefinitions();
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (i > 0) names += i + 1 == edits.size() ? last : separator;
    names += edits[i].name;
  }
  return names;
}

TEST(EditTable, RefusalsNameTheEditAndTheParameter) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(MessageOf(Request("twist")),
            "the edit must be " + EditNames(", ", " or ") + ", not 'twist'");
  EXPECT_GE(EditDefinitions().size(), 9u);
  EXPECT_EQ(MessageOf(Request("negate", {{"factor", 2}})),
            "negate takes no parameter 'factor' (it takes none)");
  EXPECT_EQ(MessageOf(Request("clamp", {{"lambda", 2}})),
            "clamp takes no parameter 'lambda' (it takes min and max)");
  EXPECT_EQ(MessageOf(Request("scale", {{"factor", inf}})),
            "scale: factor must be a finite number, not inf");
  EXPECT_EQ(MessageOf(Request("clamp", {{"min", nan}})),
            "clamp: min must be a number or +-inf (no bound), not nan");
  EXPECT_EQ(MessageOf(Request("clamp", {{"min", -inf}})), "");
  EXPECT_EQ(
      MessageOf(Request("cross_scale", {{"coarse_scale", 0}})),
      "cross_scale: coarse_scale must be a positive finite number, not 0");
  EXPECT_EQ(MessageOf(Request("bilateral", {{"range_sigma", -1}})),
            "bilateral: range_sigma must be a finite number >= 0, not -1");
  EXPECT_EQ(MessageOf(Request("bilateral", {{"range_sigma", 0}})), "");
  EXPECT_EQ(
      MessageOf(Request("laplacian", {{"filter_iterations", 2.5}})),
      "laplacian: filter_iterations must be a whole number >= 0, not 2.5");
  // Checks after the table's: a coarse scale below the targets' own.
  const Sphere s;
  TargetField coarse = TargetsFromField(s.field);
  coarse.radius = 5 * s.one_ring;
  EXPECT_THROW(ApplyEdit(Request("cross_scale"), s.context(), coarse),
               InvalidInputError);
  EXPECT_THROW(ParseName<Which>("k3", "--which"), InvalidInputError);
}

TEST(EditTable, TheDocsShowTheTable) {
  EXPECT_EQ(testing::MarkedSection(CDSP_CURVATURE_DOC, "edit table"),
            EditTableMarkdown());
}

}  // namespace
}  // namespace cdsp
