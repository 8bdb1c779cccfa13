#include "cdsp/render/edit_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/render/bitmap_font.h"
#include "cdsp/render/curvature_plots.h"

namespace cdsp {
namespace {

constexpr int kGap = 8;         // between panels and around the strip
constexpr int kBarHeight = 14;  // the color scale's bar
const std::array<std::uint8_t, 3> kGray = {200, 200, 200};

std::vector<std::array<std::uint8_t, 3>> PanelColors(const FigurePanel& panel,
                                                     double half_range) {
  std::vector<std::array<std::uint8_t, 3>> colors =
      panel.field.empty() ? std::vector<std::array<std::uint8_t, 3>>(
                                panel.mesh->num_vertices(), kGray)
                          : DivergingColors(panel.field, half_range);
  for (int v : panel.marked) colors[v] = kMarkColor;
  return colors;
}

void Paste(const RgbImage& tile, int left, int top, RgbImage& image) {
  for (int y = 0; y < tile.height; ++y)
    std::copy_n(tile.pixel(0, y), 3 * tile.width,
                &image.pixels[3 * (std::size_t(top + y) * image.width + left)]);
}

// Text centered on x, shrunk to scale 1 where scale 2 does not fit `width`.
void DrawCentered(RgbImage& image, int x, int y, int width,
                  const std::string& text) {
  TextStyle style;
  if (TextWidth(text, style) > width) style.scale = 1;
  DrawText(image, x - TextWidth(text, style) / 2, y, text, style);
}

// The bar from −half_range (left) to +half_range under [left, right), its
// ends and middle labeled, the field's name below.
void DrawColorScale(RgbImage& image, int left, int right, int top,
                    double half_range, const std::string& label) {
  for (int x = left; x < right; ++x) {
    const auto color =
        DivergingColor(2.0 * (x - left) / std::max(1, right - left - 1) - 1);
    for (int y = top; y < top + kBarHeight; ++y)
      std::copy(color.begin(), color.end(),
                &image.pixels[3 * (std::size_t(y) * image.width + x)]);
  }
  const TextStyle style;
  const int text_top = top + kBarHeight + 2;
  const std::string low = "-" + FormatNumber(half_range, 3),
                    high = "+" + FormatNumber(half_range, 3);
  DrawText(image, left, text_top, low, style);
  DrawText(image, (left + right - TextWidth("0", style)) / 2, text_top, "0",
           style);
  DrawText(image, right - TextWidth(high, style), text_top, high, style);
  DrawCentered(image, (left + right) / 2, text_top + TextHeight(style),
               right - left, label);
}

}  // namespace

double FieldRange(const std::vector<double>& values) {
  if (values.empty()) return 1;
  std::vector<double> magnitudes(values.size());
  std::transform(values.begin(), values.end(), magnitudes.begin(),
                 [](double v) { return std::abs(v); });
  const double range = Percentile(std::move(magnitudes), 95);
  return range > 1e-300 ? range : 1;
}

Figure RenderFigure(const std::vector<FigurePanel>& panels,
                    const FigureOptions& options) {
  if (options.panel_size < 16 || options.panel_size > 4096)
    throw InvalidInputError(
        "figure: the panel size must be between 16 and 4096 pixels");
  RenderOptions view = options.view;
  std::vector<const Mesh*> meshes;
  double half_range = options.field_half_range;
  int first_colored = -1, last_colored = -1;
  for (int i = 0; i < static_cast<int>(panels.size()); ++i) {
    const FigurePanel& panel = panels[i];
    if (panel.mesh == nullptr)
      throw InvalidInputError("figure: panel '" + panel.name + "' has no mesh");
    if (!panel.field.empty() &&
        static_cast<int>(panel.field.size()) != panel.mesh->num_vertices())
      throw InvalidInputError("figure: panel '" + panel.name +
                              "' has a field of the wrong size");
    for (int v : panel.marked)
      if (v < 0 || v >= panel.mesh->num_vertices())
        throw InvalidInputError("figure: panel '" + panel.name +
                                "' marks vertex " + std::to_string(v) +
                                ", which it does not have");
    meshes.push_back(panel.mesh);
    if (panel.field.empty()) continue;
    if (first_colored < 0) first_colored = i;
    last_colored = i;
    if (!(half_range > 0)) half_range = FieldRange(panel.field);
  }
  if (view.frame_radius <= 0) FrameMeshes(meshes, view);
  RenderOptions tile = view;
  tile.width = tile.height = options.panel_size;

  const int n = static_cast<int>(panels.size()), size = options.panel_size;
  const int text_height = TextHeight(TextStyle{});
  const int title_height = options.title.empty() ? 0 : text_height + kGap;
  const int panels_top = kGap + title_height + text_height + kGap / 2;
  const int scale_top = panels_top + size + kGap / 2;
  Figure figure;
  RgbImage& strip = figure.strip;
  strip.width = n * size + (n + 1) * kGap;
  strip.height = scale_top +
                 (first_colored >= 0 ? kBarHeight + 2 + 2 * text_height : 0) +
                 kGap;
  strip.pixels.assign(3 * std::size_t(strip.width) * strip.height, 255);
  if (!options.title.empty())
    DrawCentered(strip, strip.width / 2, kGap, strip.width - 2 * kGap,
                 options.title);
  for (int i = 0; i < n; ++i) {
    const std::vector<std::array<std::uint8_t, 3>> colors =
        PanelColors(panels[i], half_range);
    figure.pictures.push_back(RenderMesh(*panels[i].mesh, colors, view));
    const int left = kGap + i * (size + kGap);
    Paste(RenderMesh(*panels[i].mesh, colors, tile), left, panels_top, strip);
    DrawCentered(strip, left + size / 2, kGap + title_height, size,
                 panels[i].label);
  }
  if (first_colored >= 0) {
    DrawColorScale(strip, kGap + first_colored * (size + kGap),
                   (last_colored + 1) * (size + kGap), scale_top, half_range,
                   options.field_label);
  }
  return figure;
}

std::vector<FigurePanel> EditPanels(const Mesh& before, const Mesh& after,
                                    std::vector<double> original,
                                    std::vector<double> target,
                                    std::vector<double> achieved) {
  std::vector<FigurePanel> panels;
  panels.push_back({"before", "before", &before, {}, {}});
  panels.push_back({"after", "after", &after, {}, {}});
  panels.push_back(
      {"original", "original H", &before, std::move(original), {}});
  panels.push_back({"target", "target H", &before, std::move(target), {}});
  panels.push_back({"achieved", "achieved H", &after, std::move(achieved), {}});
  return panels;
}

void MarkResultVertices(const std::vector<int>& vertices,
                        std::vector<FigurePanel>& panels) {
  if (vertices.empty()) return;
  for (FigurePanel& panel : panels)
    if (panel.name == "after" || panel.name == "achieved") {
      panel.marked = vertices;
      panel.label += " (" + std::to_string(vertices.size()) + " flagged)";
    }
}

std::vector<double> TargetMeanCurvatures(const TargetField& targets,
                                         const CurvatureField& original) {
  std::vector<double> h(targets.size());
  for (int v = 0; v < targets.size(); ++v)
    h[v] = targets.mask[v] == 0 ? original.mean(v)
                                : 0.5 * (targets.k1[v] + targets.k2[v]);
  return h;
}

std::vector<FileContent> FigureFiles(const std::vector<FigurePanel>& panels,
                                     const FigureOptions& options,
                                     const std::string& stem,
                                     bool colored_meshes) {
  FigureOptions resolved = options;
  for (const FigurePanel& panel : panels)
    if (resolved.field_half_range == 0 && !panel.field.empty())
      resolved.field_half_range = FieldRange(panel.field);
  const Figure figure = RenderFigure(panels, resolved);
  std::vector<FileContent> files;
  WriteOptions binary;
  binary.binary = true;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const std::string name = stem + panels[k].name;
    files.push_back({name + ".png", EncodePng(figure.pictures[k])});
    if (!colored_meshes || panels[k].field.empty()) continue;
    VertexAttributes attributes;
    attributes.colors =
        DivergingColors(panels[k].field, resolved.field_half_range);
    attributes.scalars = {{"H", panels[k].field}};
    files.push_back(
        {name + ".ply",
         MeshFileContent(name + ".ply", *panels[k].mesh, binary, &attributes)});
  }
  files.push_back({stem + "strip.png", EncodePng(figure.strip)});
  return files;
}

}  // namespace cdsp
