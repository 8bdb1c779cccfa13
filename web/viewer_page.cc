#include "cdsp/web/viewer_page.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/curvature/score.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/edit_figure.h"
#include "web_assets.h"

namespace cdsp {
namespace {

std::string Base64(const void* data, std::size_t size) {
  static const char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t chunk = bytes[i] << 16 |
                                (i + 1 < size ? bytes[i + 1] << 8 : 0) |
                                (i + 2 < size ? bytes[i + 2] : 0);
    out += kDigits[chunk >> 18 & 63];
    out += kDigits[chunk >> 12 & 63];
    out += i + 1 < size ? kDigits[chunk >> 6 & 63] : '=';
    out += i + 2 < size ? kDigits[chunk & 63] : '=';
  }
  return out;
}

// Values as base64 float32, the page's compact layout.
std::string Float32Base64(const std::vector<double>& values) {
  std::vector<float> single(values.begin(), values.end());
  return Base64(single.data(), single.size() * sizeof(float));
}

nlohmann::ordered_json MeshJson(const Mesh& mesh, bool with_faces) {
  nlohmann::ordered_json j = {{"vertices", mesh.num_vertices()},
                              {"positions", Float32Base64(mesh.positions)}};
  if (with_faces) {
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh.faces.size());
    for (const auto& face : mesh.faces)
      for (int v : face) indices.push_back(static_cast<std::uint32_t>(v));
    j["faces"] = Base64(indices.data(), indices.size() * sizeof(std::uint32_t));
  }
  return j;
}

// Both sides' values, for a range that fits both.
std::vector<double> BothSides(const ViewerField& field) {
  std::vector<double> both = field.before;
  both.insert(both.end(), field.after.begin(), field.after.end());
  return both;
}

nlohmann::ordered_json FieldJson(const ViewerField& field, int vertices) {
  for (const auto* side : {&field.before, &field.after})
    if (!side->empty() && static_cast<int>(side->size()) != vertices)
      throw InvalidInputError("viewer page: field '" + field.name + "' has " +
                              std::to_string(side->size()) + " values for " +
                              std::to_string(vertices) + " vertices");
  const double half_range =
      field.half_range > 0 ? field.half_range : FieldRange(BothSides(field));
  nlohmann::ordered_json j = {{"name", field.name},
                              {"label", field.label},
                              {"help", field.help},
                              {"signed", field.signed_values},
                              {"half_range", half_range}};
  for (const auto& [key, side] :
       {std::pair<const char*, const std::vector<double>*>{"before",
                                                           &field.before},
        {"after", &field.after}})
    j[key] = side->empty() ? nlohmann::ordered_json()
                           : nlohmann::ordered_json(Float32Base64(*side));
  return j;
}

// The diverging scale's colors at t = −1, −0.5, 0, 0.5, 1 (DivergingColor),
// so that the page colors exactly as the renders do.
nlohmann::ordered_json ColorStops() {
  nlohmann::ordered_json stops = nlohmann::ordered_json::array();
  for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const auto color = DivergingColor(t);
    stops.push_back({color[0], color[1], color[2]});
  }
  return stops;
}

std::string HtmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// JSON inside a <script> element: "</" would end the element early.
std::string ScriptSafeJson(const nlohmann::ordered_json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/')
      out += "\\";
  }
  return out;
}

// The page around `body_script`, which starts the viewer or the studio.
std::string Page(const std::string& title, const std::string& data_json,
                 const std::string& body_script, bool studio) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\">\n<meta name=\"viewport\" "
      "content=\"width=device-width, initial-scale=1\">\n<link rel=\"icon\" "
      "href=\"data:,\">\n<title>" +
      HtmlEscaped(title) + "</title>\n<style>\n" + web_assets::kViewerCss +
      "</style>\n</head>\n<body>\n<div id=\"cdsp-app\"></div>\n";
  if (!data_json.empty())
    html += "<script type=\"application/json\" id=\"cdsp-data\">" + data_json +
            "</script>\n";
  html += std::string("<script>\n") + web_assets::kThreeJs + "\n</script>\n" +
          "<script>\n" + web_assets::kOrbitControlsJs + "\n</script>\n" +
          "<script>\n" + web_assets::kViewerJs + "\n</script>\n";
  if (studio)
    html += std::string("<script>\n") + web_assets::kStudioJs + "\n</script>\n";
  html += "<script>\n" + body_script + "\n</script>\n</body>\n</html>\n";
  return html;
}

std::vector<ViewerField> CurvatureFields(const CurvatureField& before,
                                         const CurvatureField* after) {
  auto of = [](const CurvatureField& f, int which) {
    std::vector<double> values(f.size());
    for (int v = 0; v < f.size(); ++v)
      values[v] = which == 0   ? f.k1[v]
                  : which == 1 ? f.k2[v]
                  : which == 2 ? f.mean(v)
                               : f.gaussian(v);
    return values;
  };
  const char* names[] = {"k1", "k2", "H", "K"};
  const char* labels[] = {"κ1", "κ2", "H", "K"};
  const char* helps[] = {
      "the larger principal curvature", "the smaller principal curvature",
      "mean curvature (κ1 + κ2) / 2", "Gaussian curvature κ1 κ2"};
  std::vector<ViewerField> fields;
  for (int which = 0; which < 4; ++which)
    fields.push_back(
        {names[which], labels[which], helps[which], of(before, which),
         after != nullptr ? of(*after, which) : std::vector<double>(), true,
         0});
  return fields;
}

std::vector<ViewerMarks> Marks(const std::vector<bool>& fixed,
                               const std::vector<bool>& region,
                               const std::vector<int>& flagged) {
  std::vector<ViewerMarks> marks;
  marks.push_back(
      {"fixed", "fixed vertices", "#2a9d3f", SelectedVertices(fixed)});
  marks.push_back(
      {"region", "edit region", "#e0a000", SelectedVertices(region)});
  marks.push_back({"flagged", "flagged by shape sanity", "#d00000", flagged});
  return marks;
}

}  // namespace

std::vector<int> SelectedVertices(const std::vector<bool>& selection) {
  std::vector<int> vertices;
  for (std::size_t v = 0; v < selection.size(); ++v)
    if (selection[v]) vertices.push_back(static_cast<int>(v));
  return vertices;
}

std::string IndexHtml(const std::string& title,
                      const std::vector<IndexEntry>& entries) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<link rel=\"icon\" href=\"data:,\">\n<title>" +
      HtmlEscaped(title) +
      "</title>\n<style>\nbody { font: 14px/1.4 system-ui, sans-serif; "
      "margin: 16px; }\ntable { border-collapse: collapse; }\ntd, th { "
      "padding: 4px 10px; border-bottom: 1px solid #ddd; text-align: left; "
      "vertical-align: top; }\nimg { max-height: 90px; }\n</style>\n"
      "</head>\n<body>\n<h1>" +
      HtmlEscaped(title) + "</h1>\n<table>\n";
  for (const IndexEntry& e : entries) {
    html += "<tr><td><a href=\"" + HtmlEscaped(e.page) + "\">" +
            HtmlEscaped(e.name) + "</a><br>" + HtmlEscaped(e.description) +
            "</td><td>";
    for (const auto& [label, value] : e.figures)
      html += HtmlEscaped(label) + " " + HtmlEscaped(value) + "<br>";
    html += "</td><td>";
    if (!e.picture.empty())
      html += "<a href=\"" + HtmlEscaped(e.page) + "\"><img src=\"" +
              HtmlEscaped(e.picture) + "\" alt=\"" + HtmlEscaped(e.name) +
              "\"></a>";
    html += "</td></tr>\n";
  }
  return html + "</table>\n</body>\n</html>\n";
}

nlohmann::ordered_json ViewerData(const ViewerPage& page) {
  const int vertices = page.before.num_vertices();
  const bool has_after = page.after.num_vertices() > 0;
  if (has_after && (page.after.num_vertices() != vertices ||
                    page.after.faces != page.before.faces))
    throw InvalidInputError(
        "viewer page: the result does not have the input's vertices and "
        "faces");
  nlohmann::ordered_json j = {{"title", page.title},
                              {"before", MeshJson(page.before, true)}};
  j["after"] =
      has_after ? MeshJson(page.after, false) : nlohmann::ordered_json();
  j["view"] = {{"azimuth_degrees", page.azimuth_degrees},
               {"elevation_degrees", page.elevation_degrees}};
  j["color_stops"] = ColorStops();
  // What the page warns about (core/shape_sanity.h): σ does not see it.
  j["sanity"] = {{"stretch_contrast_limit", kStretchContrastLimit},
                 {"roughness_limit", kRoughnessLimit},
                 {"spike_level", kSpikeLevel},
                 {"crease_share_limit", kCreaseShareLimit}};
  nlohmann::ordered_json& fields = j["fields"] =
      nlohmann::ordered_json::array();
  for (const ViewerField& field : page.fields)
    fields.push_back(FieldJson(field, vertices));
  nlohmann::ordered_json& marks = j["marks"] = nlohmann::ordered_json::array();
  for (const ViewerMarks& mark : page.marks) {
    for (int v : mark.vertices)
      if (v < 0 || v >= vertices)
        throw InvalidInputError("viewer page: marked vertex " +
                                std::to_string(v) + " of '" + mark.name +
                                "' does not exist");
    marks.push_back({{"name", mark.name},
                     {"label", mark.label},
                     {"color", mark.color},
                     {"vertices", mark.vertices}});
  }
  j["report"] = page.report;
  return j;
}

std::string ViewerHtml(const ViewerPage& page) {
  return ViewerHtml(page.title, ViewerData(page));
}

std::string ViewerHtml(const std::string& title,
                       const nlohmann::ordered_json& data) {
  return Page(title, ScriptSafeJson(data),
              "CdspViewer.start(document.getElementById('cdsp-app'), "
              "JSON.parse(document.getElementById('cdsp-data').textContent));",
              false);
}

std::string EditTitle(const std::string& input, const std::string& op,
                      double sigma) {
  char text[64];
  std::snprintf(text, sizeof text, ", σ %.3f", sigma);
  return input + ": " + op + text;
}

std::string StudioHtml() {
  return Page("cdsp studio", "",
              "CdspStudio.start(document.getElementById('cdsp-app'));", true);
}

ViewerPage EditViewerPage(const std::string& title, const Mesh& input,
                          const Mesh& result, const TargetField* targets,
                          const std::vector<bool>& fixed,
                          const std::vector<bool>& region,
                          const std::vector<int>& flagged,
                          const ReconstructionOptions& options,
                          nlohmann::ordered_json report) {
  const MeshTopology topology = BuildTopology(input);
  const RegionSet regions =
      BuildRegions(input, topology, targets != nullptr ? targets->radius : 0,
                   options.region_reach);
  const CurvatureField before =
      ComputeCurvatureField(input, topology, regions, options.principal_rule);
  const CurvatureField after =
      ComputeCurvatureField(result, topology, regions, options.principal_rule);
  ViewerPage page;
  page.title = title;
  page.before = input;
  page.after = result;
  page.fields = CurvatureFields(before, &after);
  page.marks = Marks(fixed, region, flagged);
  page.report = std::move(report);
  // H and the target H on one range.
  page.fields[2].half_range = FieldRange(BothSides(page.fields[2]));
  if (targets == nullptr) return page;
  page.fields.push_back({"target_H",
                         "target H",
                         "the mean curvature the targets ask for (on the "
                         "input; its own where a vertex has none)",
                         TargetMeanCurvatures(*targets, before),
                         {},
                         true,
                         page.fields[2].half_range});
  page.fields.push_back({"error",
                         "|target − achieved|",
                         "distance of the result's κ1, κ2 from their targets: "
                         "where σ was lost",
                         {},
                         TargetErrors(*targets, after),
                         false,
                         0});
  return page;
}

ViewerPage InputViewerPage(const std::string& title, const Mesh& input,
                           const ReconstructionOptions& options) {
  const MeshTopology topology = BuildTopology(input);
  const CurvatureField field =
      ComputeCurvatureField(input, topology, BuildRegions(input, topology, 0),
                            options.principal_rule);
  ViewerPage page;
  page.title = title;
  page.before = input;
  page.fields = CurvatureFields(field, nullptr);
  return page;
}

}  // namespace cdsp
