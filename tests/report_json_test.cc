#include "cdsp/solver/report_json.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cdsp {
namespace {

TEST(ReportJson, SigmaFirstEveryFieldUnderItsNameAndNanAsNull) {
  ReconstructionReport report;
  report.sigma = 0.75;
  report.sigma_per_scale = {std::nan(""), 0.5};
  report.rejected_by_guard = 3;
  report.factorizations = 11;
  report.metric_scale = 1.0 / 9;
  report.smallest_angle_degrees = 8.5;
  report.jacobian_nonzeros = 1234567890123L;
  report.energy_before = {{"curvature", 4}, {"metric", 0}};
  report.energy_after = {{"curvature", 1}, {"metric", 0.5}};
  report.max_stretch_contrast = 4.5;
  report.worst_roughness_vertex = 17;
  report.flagged_vertices = {3, 17};
  report.stopped_at_shape_bound = true;
  report.similarity_scale = 2.5;
  report.linear_solver = LinearSolver::kConjugateGradients;
  report.stop_reason = StopReason::kShapeBound;
  report.shortfall = "sigma 0.1 is below half of its bound 1";
  report.metric_stiffening = 3;
  report.stalled_by_triangles = true;
  report.new_creases = 12;
  report.max_bend_growth_degrees = 61.5;
  report.max_metric_stiffening_reached = 9;
  const nlohmann::ordered_json j = ReportToJson(report);
  EXPECT_EQ(j.begin().key(), "sigma");
  EXPECT_EQ(j["sigma"], 0.75);
  // Written out, a NaN is null.
  EXPECT_NE(j.dump().find("\"sigma_per_scale\":[null,0.5]"), std::string::npos)
      << j.dump();
  EXPECT_EQ(j["rejected_by_guard"], 3);
  EXPECT_EQ(j["factorizations"], 11);
  EXPECT_EQ(j["metric_scale"], 1.0 / 9);
  EXPECT_EQ(j["smallest_angle_degrees"], 8.5);
  EXPECT_EQ(j["jacobian_nonzeros"], 1234567890123L);
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["energy_before"]["curvature"], 4);
  EXPECT_EQ(j["energy_after"]["metric"], 0.5);
  EXPECT_EQ(j["max_stretch_contrast"], 4.5);
  EXPECT_EQ(j["worst_roughness_vertex"], 17);
  EXPECT_EQ(j["flagged_vertices"].get<std::vector<int>>(),
            (std::vector<int>{3, 17}));
  EXPECT_EQ(j["stopped_at_shape_bound"], true);
  EXPECT_EQ(j["similarity_scale"], 2.5);
  EXPECT_EQ(j["linear_solver"], "cgnr");
  EXPECT_EQ(j["stop_reason"], "shape_bound");
  EXPECT_EQ(j["shortfall"], "sigma 0.1 is below half of its bound 1");
  EXPECT_EQ(j["metric_stiffening"], 3);
  EXPECT_EQ(j["max_metric_stiffening_reached"], 9);
  EXPECT_EQ(j["stalled_by_triangles"], true);
  EXPECT_EQ(j["new_creases"], 12);
  EXPECT_EQ(j["max_bend_growth_degrees"], 61.5);
  EXPECT_EQ(j.size(), 59u);  // one key per field of the report
}

TEST(ReportJson, EachLevelOfASolveOnSeveralLevels) {
  ReconstructionReport report;
  EXPECT_FALSE(ReportToJson(report).contains("levels"));  // one level
  LevelReport coarse, fine;
  coarse.vertices = 8000;
  fine.vertices = 52103;
  fine.start_sigma = -0.18;
  fine.start_kept = true;
  fine.pulled_back = 3;
  fine.carry_smoothing = 150;
  fine.linear_solver = LinearSolver::kConjugateGradients;
  fine.stop_reason = StopReason::kLevelGain;
  report.levels = {coarse, fine};
  const nlohmann::ordered_json j = ReportToJson(report)["levels"];
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["vertices"], 8000);
  EXPECT_EQ(j[0]["start_kept"], false);
  EXPECT_EQ(j[0]["linear_solver"], "sparse_cholesky");
  EXPECT_EQ(j[1]["start_sigma"], -0.18);
  EXPECT_EQ(j[1]["start_kept"], true);
  EXPECT_EQ(j[1]["pulled_back"], 3);
  EXPECT_EQ(j[0]["carry_smoothing"], 0);
  EXPECT_EQ(j[1]["carry_smoothing"], 150);
  EXPECT_EQ(j[1]["linear_solver"], "cgnr");
  EXPECT_EQ(j[0]["stop_reason"], "outer_iteration_limit");
  EXPECT_EQ(j[1]["stop_reason"], "level_gain");
}

TEST(ReportJson, OptionsByTheirNames) {
  ReconstructionOptions options;
  options.metric = MetricTerm::kIsometric;
  options.strategy = StepStrategy::kDogleg;
  options.metric_weight = 300;
  const nlohmann::ordered_json j = OptionsToJson(options);
  EXPECT_EQ(j["metric"], "isometric");
  EXPECT_EQ(j["strategy"], "dogleg");
  EXPECT_EQ(j["principal_rule"], "tangent_plane");
  EXPECT_EQ(j["ordering"], "nested_dissection");
  EXPECT_EQ(j["metric_weight"], 300);
  EXPECT_EQ(j["max_lm_steps"], options.max_lm_steps);
  EXPECT_FALSE(j.contains("progress"));
}

// Every option OptionsToJson writes reads back by name, and only those.
TEST(ReportJson, OptionsFromJsonReadsWhatOptionsToJsonWrites) {
  ReconstructionOptions changed;
  changed.metric = MetricTerm::kIsometric;
  changed.metric_weight = 250;
  changed.max_lm_steps = 5;
  changed.fold_guard = false;
  changed.ordering = FillOrdering::kSolverDefault;
  changed.single_solve = false;
  changed.max_trust_radius = 100;
  const nlohmann::ordered_json written = OptionsToJson(changed);
  const ReconstructionOptions read =
      OptionsFromJson(nlohmann::json::parse(written.dump()));
  EXPECT_EQ(OptionsToJson(read), written);
  EXPECT_EQ(OptionsFromJson(nlohmann::json::object()).metric_weight,
            ReconstructionOptions().metric_weight);
  EXPECT_THROW(OptionsFromJson({{"metric_wieght", 1}}), InvalidInputError);
  EXPECT_THROW(OptionsFromJson({{"metric", "rigid"}}), InvalidInputError);
  EXPECT_THROW(OptionsFromJson({{"max_lm_steps", 2.5}}), InvalidInputError);
  EXPECT_THROW(OptionsFromJson({{"fold_guard", 1}}), InvalidInputError);
  EXPECT_EQ(OptionsFromJson({{"metric_weight", 7}}).metric_weight, 7);
}

}  // namespace
}  // namespace cdsp
