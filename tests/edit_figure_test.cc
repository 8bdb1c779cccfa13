// Labeled pictures: the bitmap font and the edit figure (renders, strip,
// color scale).
#include "cdsp/render/edit_figure.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/render/bitmap_font.h"

namespace cdsp {
namespace {

RgbImage White(int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(3 * width * height, 255);
  return image;
}

bool Inked(const RgbImage& image, int x, int y) {
  return image.pixel(x, y)[0] != 255;
}

// The inked pixels' bounding box: {left, top, right, bottom}, exclusive.
std::array<int, 4> InkBox(const RgbImage& image, int x0, int y0, int x1,
                          int y1) {
  std::array<int, 4> box = {x1, y1, x0, y0};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (Inked(image, x, y))
        box = {std::min(box[0], x), std::min(box[1], y),
               std::max(box[2], x + 1), std::max(box[3], y + 1)};
  return box;
}

TEST(BitmapFont, MeasuresAndDrawsInsideItsCells) {
  const TextStyle style;  // scale 2: 12 × 20 pixel cells
  EXPECT_EQ(TextWidth("H0", style), 24);
  EXPECT_EQ(TextWidth("κ → σ", style), 5 * 12);  // UTF-8: five characters
  EXPECT_EQ(TextHeight(style), 20);
  RgbImage image = White(60, 30);
  DrawText(image, 5, 3, "H", style);
  // 'H': both 7-row stems, 5 columns wide, from the cell's top-left corner.
  EXPECT_EQ(InkBox(image, 0, 0, 60, 30), (std::array<int, 4>{5, 3, 15, 17}));
  EXPECT_TRUE(Inked(image, 5, 10) && Inked(image, 14, 10) &&
              !Inked(image, 9, 4));
  EXPECT_EQ(image.pixel(5, 3)[0], style.color[0]);
}

TEST(BitmapFont, DescendersUnknownCharactersAndClipping) {
  const TextStyle style{1, {0, 0, 0}};
  RgbImage g = White(10, 12);
  DrawText(g, 0, 0, "g", style);
  EXPECT_EQ(InkBox(g, 0, 0, 10, 12)[3], 9);  // below the baseline (row 6)
  RgbImage unknown = White(10, 12), question = White(10, 12);
  DrawText(unknown, 0, 0, "\xe2\x98\x83", style);  // U+2603, not in the font
  DrawText(question, 0, 0, "?", style);
  EXPECT_EQ(unknown.pixels, question.pixels);
  RgbImage clipped = White(4, 4);
  DrawText(clipped, -3, -3, "WWW", style);  // no write outside the image
  EXPECT_TRUE(Inked(clipped, 0, 0) || Inked(clipped, 1, 0) ||
              Inked(clipped, 0, 1));
}

TEST(EditFigure, StripHoldsEveryPanelLabeledWithTheColorScale) {
  const Mesh before = Icosphere(2, 1).mesh;
  Mesh after = before;
  for (double& x : after.positions) x *= 0.8;
  const std::vector<double> h(before.num_vertices(), 1.0),
      lower(before.num_vertices(), 0.5);
  std::vector<FigurePanel> panels = EditPanels(before, after, h, lower, lower);
  ASSERT_EQ(panels.size(), 5u);
  EXPECT_EQ(panels[0].name, "before");
  EXPECT_EQ(panels[4].name, "achieved");
  EXPECT_EQ(panels[4].mesh, &after);
  FigureOptions options;
  options.view.width = options.view.height = 64;
  options.panel_size = 48;
  options.title = "sphere: scale";
  const Figure figure = RenderFigure(panels, options);
  ASSERT_EQ(figure.pictures.size(), 5u);
  EXPECT_EQ(figure.pictures[0].width, 64);
  const RgbImage& strip = figure.strip;
  EXPECT_EQ(strip.width, 5 * 48 + 6 * 8);
  // One view for all: the smaller sphere leaves more white around it.
  auto inked = [](const RgbImage& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) count += Inked(image, x, y);
    return count;
  };
  EXPECT_LT(inked(figure.pictures[1]), inked(figure.pictures[0]));
  // Labels above the panels; the color bar under the three colored panels
  // only, blue at its left end and red at its right.
  const int bar_y = strip.height - 8 - 2 * 20 - 2 - 7;
  EXPECT_FALSE(Inked(strip, 8 + 24, bar_y));  // under "before"
  const std::uint8_t* left = strip.pixel(2 * (48 + 8) + 8, bar_y);
  const std::uint8_t* right = strip.pixel(5 * (48 + 8) - 1, bar_y);
  EXPECT_GT(left[2], left[0]);
  EXPECT_GT(right[0], right[2]);
  EXPECT_GT(inked(figure.strip), 0);
  // Gray panels without a field make a strip with no color scale.
  const Figure plain = RenderFigure({panels[0], panels[1]}, options);
  EXPECT_LT(plain.strip.height, strip.height);
}

TEST(EditFigure, RefusesBadPanelsAndSizes) {
  const Mesh sphere = Icosphere(1, 1).mesh;
  FigureOptions options;
  options.view.width = options.view.height = 32;
  EXPECT_THROW(RenderFigure({{"x", "x", nullptr, {}, {}}}, options),
               InvalidInputError);
  EXPECT_THROW(RenderFigure({{"x", "x", &sphere, {1, 2}, {}}}, options),
               InvalidInputError);
  options.panel_size = 8;
  EXPECT_THROW(RenderFigure({{"x", "x", &sphere, {}, {}}}, options),
               InvalidInputError);
}

TEST(FieldRange, NinetyFifthPercentileOfMagnitudesOrOne) {
  std::vector<double> values;
  for (int i = -100; i <= 100; ++i) values.push_back(i);
  EXPECT_NEAR(FieldRange(values), 95, 1e-9);
  EXPECT_EQ(FieldRange(std::vector<double>(10, 0.0)), 1);
  EXPECT_EQ(FieldRange({}), 1);
}

TEST(MeanCurvatures, HalfTheSum) {
  EXPECT_EQ(MeanCurvatures({2, -1}, {0, -3}), (std::vector<double>{1, -2}));
}

}  // namespace
}  // namespace cdsp
