// The viewer page's data and the studio's requests, without a browser or a
// network (tests/browser drives both in Chromium).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/edit_table.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/web/studio.h"
#include "cdsp/web/viewer_page.h"

namespace cdsp {
namespace {

std::vector<std::uint8_t> FromBase64(const std::string& text) {
  auto digit = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : 63;
  };
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i + 3 < text.size(); i += 4) {
    const std::uint32_t chunk =
        digit(text[i]) << 18 | digit(text[i + 1]) << 12 |
        (text[i + 2] == '=' ? 0 : digit(text[i + 2]) << 6) |
        (text[i + 3] == '=' ? 0 : digit(text[i + 3]));
    bytes.push_back(chunk >> 16 & 255);
    if (text[i + 2] != '=') bytes.push_back(chunk >> 8 & 255);
    if (text[i + 3] != '=') bytes.push_back(chunk & 255);
  }
  return bytes;
}

template <typename T>
std::vector<T> Decode(const std::string& text) {
  const std::vector<std::uint8_t> bytes = FromBase64(text);
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

TEST(ViewerPage, DataHoldsTheMeshesFieldsAndMarksCompactly) {
  ViewerPage page;
  page.title = "t";
  page.before = Icosphere(1, 1).mesh;
  page.after = page.before;
  page.after.positions[0] += 0.25;
  const int n = page.before.num_vertices();
  std::vector<double> ramp(n);
  for (int v = 0; v < n; ++v) ramp[v] = v - 20;
  page.fields.push_back({"ramp", "ramp", "", ramp, {}, true, 0});
  page.fields.push_back({"size", "size", "", {}, ramp, false, 7});
  page.marks.push_back({"m", "m", "#ff0000", {0, 5}});
  const nlohmann::ordered_json data = ViewerData(page);

  const std::vector<float> before =
      Decode<float>(data["before"]["positions"].get<std::string>());
  ASSERT_EQ(before.size(), page.before.positions.size());
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_EQ(before[i], static_cast<float>(page.before.positions[i]));
  EXPECT_EQ(Decode<float>(data["after"]["positions"].get<std::string>())[0],
            static_cast<float>(page.after.positions[0]));
  const std::vector<std::uint32_t> faces =
      Decode<std::uint32_t>(data["before"]["faces"].get<std::string>());
  ASSERT_EQ(faces.size(), 3 * page.before.faces.size());
  EXPECT_EQ(faces[4], static_cast<std::uint32_t>(page.before.faces[1][1]));
  EXPECT_FALSE(data["after"].contains("faces"));  // the input's serve both

  EXPECT_EQ(Decode<float>(data["fields"][0]["before"].get<std::string>())[3],
            -17.f);
  EXPECT_TRUE(data["fields"][0]["after"].is_null());
  // The range: FieldRange (the 95th percentile of |value|) unless given.
  EXPECT_GT(data["fields"][0]["half_range"].get<double>(), 15);
  EXPECT_LT(data["fields"][0]["half_range"].get<double>(), 21);
  EXPECT_EQ(data["fields"][1]["half_range"].get<double>(), 7);
  EXPECT_EQ(data["marks"][0]["vertices"], nlohmann::ordered_json({0, 5}));
  EXPECT_EQ(data["color_stops"].size(), 5u);
}

TEST(ViewerPage, RefusesFieldsAndMarksThatDoNotFit) {
  ViewerPage page;
  page.before = Icosphere(1, 1).mesh;
  page.fields.push_back({"short", "short", "", {1, 2}, {}, true, 0});
  EXPECT_THROW(ViewerData(page), InvalidInputError);
  page.fields.clear();
  page.marks.push_back({"m", "m", "#000000", {page.before.num_vertices()}});
  EXPECT_THROW(ViewerData(page), InvalidInputError);
  page.marks.clear();
  page.after = Icosphere(2, 1).mesh;
  EXPECT_THROW(ViewerData(page), InvalidInputError);
}

TEST(ViewerPage, NoTextCanEndItsScriptEarly) {
  ViewerPage page;
  page.title = "</script><script>alert(1)</script>";
  page.before = Icosphere(1, 1).mesh;
  page.report = {{"input", "</script><b>x</b>"}};
  const std::string html = ViewerHtml(page);
  // Each of the page's five scripts ends once; the title is escaped.
  std::size_t ends = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos;
       at = html.find("</script>", at + 1))
    ++ends;
  EXPECT_EQ(ends, 5u);
  EXPECT_NE(html.find("<title>&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("OrbitControls"), std::string::npos);
}

TEST(ViewerPage, AnEditsPageHasEveryFieldAtTheTargetsScale) {
  const Mesh mesh = Ellipsoid(2, 1, 0.8, 0.6).mesh;
  TargetField targets = MeshCurvatureTargets(mesh);
  std::vector<bool> region(mesh.num_vertices(), false);
  region[3] = true;
  targets.k1[3] += 2;
  targets.mask[4] = 0;
  const ViewerPage page = EditViewerPage("e", mesh, mesh, &targets,
                                         std::vector<bool>(mesh.num_vertices()),
                                         region, {7}, {}, {{"sigma", 0.5}});
  std::vector<std::string> names;
  for (const ViewerField& f : page.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"k1", "k2", "H", "K", "target_H",
                                             "error"}));
  const ViewerField& error = page.fields.back();
  EXPECT_NEAR(error.after[3], 2, 1e-12);  // the result is the input
  EXPECT_EQ(error.after[4], 0);
  EXPECT_NEAR(page.fields[4].before[3], page.fields[2].before[3] + 1, 1e-12);
  EXPECT_EQ(page.fields[4].half_range, page.fields[2].half_range);
  EXPECT_EQ(page.marks[1].vertices, std::vector<int>{3});
  EXPECT_EQ(page.marks[2].vertices, std::vector<int>{7});
  // Without targets: the curvatures only.
  EXPECT_EQ(EditViewerPage("e", mesh, mesh, nullptr, {}, {}, {}, {}, {})
                .fields.size(),
            4u);
}

StudioRequest Request(const std::string& method, const std::string& path,
                      const std::string& body = "") {
  StudioRequest r;
  r.method = method;
  r.path = path;
  r.body = body;
  if (method == "POST") r.headers["x-cdsp"] = "1";
  return r;
}

StudioRequest Get(const std::string& path) { return Request("GET", path); }

StudioRequest Post(const std::string& path, const std::string& body) {
  return Request("POST", path, body);
}

// An upload of `body` as the file `name`.
StudioRequest Upload(const std::string& name, const std::string& body) {
  StudioRequest r = Post("/api/input", body);
  r.query["name"] = name;
  return r;
}

std::string ErrorOf(const StudioResponse& r) {
  return nlohmann::json::parse(r.body).value("error", "");
}

class StudioTest : public testing::Test {
 protected:
  StudioTest() : studio_(Icosphere(2, 1).mesh, "sphere", Options(), Limits()) {}

  static ReconstructionOptions Options() {
    ReconstructionOptions options;
    options.max_outer_iterations = 2;
    return options;
  }
  static StudioLimits Limits() {
    StudioLimits limits;
    limits.max_upload_bytes = 64 << 10;
    limits.status_wait_seconds = 0.05;
    return limits;
  }
  // Waits for the solve to end; its status.
  nlohmann::json Finished() {
    for (int i = 0; i < 20000; ++i) {
      const nlohmann::json status =
          nlohmann::json::parse(studio_.Handle(Get("/api/status")).body);
      if (status["solve"]["state"] != "running") return status;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "the solve did not end";
    return {};
  }
  Studio studio_;
};

TEST_F(StudioTest, ServesThePageAndTheEditTable) {
  const StudioResponse page = studio_.Handle(Get("/"));
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("CdspStudio.start"), std::string::npos);
  const nlohmann::json table =
      nlohmann::json::parse(studio_.Handle(Get("/api/edits")).body);
  ASSERT_EQ(table["edits"].size(), EditDefinitions().size());
  EXPECT_TRUE(table["parameters"]["min"]["default"].is_null());  // −∞
  EXPECT_EQ(table["parameters"]["factor"]["accepts"], "a finite number");
  const nlohmann::json input =
      nlohmann::json::parse(studio_.Handle(Get("/api/input")).body);
  EXPECT_EQ(input["before"]["vertices"], 162);
  EXPECT_TRUE(input["after"].is_null());
}

TEST_F(StudioTest, SolvesLikeReconstructAndOffersTheResult) {
  EXPECT_EQ(studio_.Handle(Get("/api/result")).status, 404);
  EXPECT_EQ(studio_.Handle(Get("/download/result.ply")).status, 404);
  const StudioResponse started = studio_.Handle(
      Post("/api/solve", R"({"op": "scale", "factor": 1.5, "fixed": [0, 1]})"));
  ASSERT_EQ(started.status, 202) << started.body;
  const nlohmann::json status = Finished();
  EXPECT_EQ(status["solve"]["state"], "done");
  EXPECT_EQ(status["solve"]["events"].size(), 2u);

  const Mesh sphere = Icosphere(2, 1).mesh;
  TargetField targets = MeshCurvatureTargets(sphere);
  for (double& k : targets.k1) k *= 1.5;
  for (double& k : targets.k2) k *= 1.5;
  std::vector<bool> fixed(sphere.num_vertices(), false);
  fixed[0] = fixed[1] = true;
  const ReconstructionResult expected =
      Reconstruct(sphere, {targets}, fixed, Options());
  const StudioResponse mesh = studio_.Handle(Get("/download/result.ply"));
  ASSERT_EQ(mesh.status, 200);
  EXPECT_EQ(mesh.download_name, "sphere_1_result.ply");
  EXPECT_EQ(ParseMesh("result.ply", mesh.body).positions,
            expected.mesh.positions);
  const nlohmann::json report =
      nlohmann::json::parse(studio_.Handle(Get("/download/report.json")).body);
  EXPECT_EQ(report["sigma"].get<double>(), expected.report.sigma);
  EXPECT_EQ(studio_.Handle(Get("/download/fixed.txt")).body, "0\n1\n");
  EXPECT_EQ(studio_.Handle(Get("/download/../report.json")).status, 404);
  const nlohmann::json data =
      nlohmann::json::parse(studio_.Handle(Get("/api/result")).body);
  EXPECT_FALSE(data["after"].is_null());
  EXPECT_EQ(studio_.Handle(Post("/api/stop", "{}")).status, 409);
}

TEST_F(StudioTest, RefusesBadRequestsWithTheirReason) {
  struct Case {
    StudioRequest request;
    int status;
    std::string words;
  };
  StudioRequest unmarked = Post("/api/solve", R"({"op": "negate"})");
  unmarked.headers.clear();
  const std::vector<Case> cases = {
      {unmarked, 403, "X-Cdsp"},
      {Request("PUT", "/api/solve", R"({"op": "negate"})"), 405,
       "GET and POST"},
      {Post("/api/solve", R"({"op": )"), 400, "malformed"},
      {Post("/api/solve", R"([1])"), 400, "object"},
      {Post("/api/solve", R"({"factor": 2})"), 400, "no 'op'"},
      {Post("/api/solve", R"({"op": "melt"})"), 400, "not 'melt'"},
      {Post("/api/solve", R"({"op": "scale", "factor": "x"})"), 400,
       "factor must be a finite number, not \"x\""},
      {Post("/api/solve", R"({"op": "bilateral", "spatial_sigma": -1})"), 400,
       "spatial_sigma"},
      {Post("/api/solve", R"({"op": "negate", "fixed": [162]})"), 400, "162"},
      {Post("/api/solve", R"({"op": "negate", "region": [-1]})"), 400, "-1"},
      {Post("/api/solve", R"({"op": "negate", "scale": "big"})"), 400, "scale"},
      {Post("/api/input", "OFF\n"), 400, "file name"},
      {Upload("../a.off", ""), 400, "plain name"},
      {Upload("a.txt", "x"), 422, ".txt"},
      {Upload("a.off", "OFF\n3 1 0\n0 0 0\n"), 422, "a.off"},
      {Upload("a.off", std::string(70 << 10, ' ')), 413, "limit of 64 kB"},
      {Request("DELETE", "/api/input"), 405, "GET and POST"},
      {Get("/etc/passwd"), 404, "no such page"},
      {Get("/download/report.json"), 404, "no result"},
  };
  for (const Case& c : cases) {
    const StudioResponse r = studio_.Handle(c.request);
    EXPECT_EQ(r.status, c.status) << c.request.path << " " << c.request.body;
    EXPECT_NE(ErrorOf(r).find(c.words), std::string::npos)
        << c.request.path << " " << c.request.body << ": " << ErrorOf(r);
  }
  EXPECT_EQ(studio_.Handle(Get("/api/edits")).status, 200);
}

TEST_F(StudioTest, AnUploadReplacesTheInputAndItsResult) {
  ASSERT_EQ(studio_.Handle(Post("/api/solve", R"({"op": "negate"})")).status,
            202);
  Finished();
  const std::string cube = MeshFileContent("c.off", Ellipsoid(1, 1, 1, 2).mesh);
  const StudioResponse r = studio_.Handle(Upload("cube.off", cube));
  ASSERT_EQ(r.status, 200) << r.body;
  const nlohmann::json input =
      nlohmann::json::parse(studio_.Handle(Get("/api/input")).body);
  EXPECT_EQ(input["generation"], 1);
  EXPECT_EQ(input["title"], "cube");
  EXPECT_EQ(studio_.Handle(Get("/api/result")).status, 404);
  const nlohmann::json status =
      nlohmann::json::parse(studio_.Handle(Get("/api/status")).body);
  EXPECT_TRUE(status["solve"].is_null());
  EXPECT_EQ(status["vertices"], 42);
}

TEST_F(StudioTest, AResultCanBecomeTheNextInput) {
  EXPECT_EQ(studio_.Handle(Post("/api/keep", "{}")).status, 404);
  ASSERT_EQ(
      studio_.Handle(Post("/api/solve", R"({"op": "scale", "factor": 2})"))
          .status,
      202);
  Finished();
  const Mesh result =
      ParseMesh("r.ply", studio_.Handle(Get("/download/result.ply")).body);
  const StudioResponse kept = studio_.Handle(Post("/api/keep", "{}"));
  ASSERT_EQ(kept.status, 200) << kept.body;
  const nlohmann::json input =
      nlohmann::json::parse(studio_.Handle(Get("/api/input")).body);
  EXPECT_EQ(input["title"], "sphere_1");
  EXPECT_EQ(input["generation"], 1);
  EXPECT_EQ(Decode<float>(input["before"]["positions"].get<std::string>())[0],
            static_cast<float>(result.positions[0]));
  EXPECT_EQ(studio_.Handle(Get("/api/result")).status, 404);
}

TEST_F(StudioTest, TheInputCanBecomeItsRemeshedCopy) {
  const StudioResponse r = studio_.Handle(Post("/api/remesh", "{}"));
  ASSERT_EQ(r.status, 200) << r.body;
  const nlohmann::json answer = nlohmann::json::parse(r.body);
  EXPECT_EQ(answer["name"], "sphere_remeshed");
  const nlohmann::json input =
      nlohmann::json::parse(studio_.Handle(Get("/api/input")).body);
  EXPECT_EQ(input["title"], "sphere_remeshed");
  EXPECT_EQ(input["generation"], 1);
  EXPECT_EQ(input["before"]["vertices"], answer["vertices"]);
  EXPECT_EQ(studio_.Handle(Get("/api/result")).status, 404);
}

}  // namespace
}  // namespace cdsp
