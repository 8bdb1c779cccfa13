// Plot helpers: colormap, percentiles, CSV, histogram, PNG and rendering.
#include "cdsp/render/curvature_plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"

namespace cdsp {
namespace {

TEST(Percentile, InterpolatesBetweenSortedValues) {
  EXPECT_EQ(Percentile({5, 1, 3}, 0), 1);
  EXPECT_EQ(Percentile({5, 1, 3}, 50), 3);
  EXPECT_EQ(Percentile({5, 1, 3}, 75), 4);
  EXPECT_EQ(Percentile({5, 1, 3}, 100), 5);
  EXPECT_THROW(Percentile({}, 50), InvalidInputError);
  EXPECT_THROW(Percentile({1}, 101), InvalidInputError);
}

TEST(DivergingColor, BlueNeutralRed) {
  const auto blue = DivergingColor(-1), neutral = DivergingColor(0),
             red = DivergingColor(1);
  EXPECT_GT(blue[2], blue[0]);
  EXPECT_EQ(neutral[0], neutral[1]);
  EXPECT_EQ(neutral[1], neutral[2]);
  EXPECT_GT(red[0], red[2]);
  EXPECT_EQ(DivergingColor(-7), blue);  // clamped
  EXPECT_EQ(DivergingColors({-2, 0, 2}, 2),
            (std::vector<std::array<std::uint8_t, 3>>{blue, neutral, red}));
}

TEST(CurvatureCsv, HeaderAndOneRowPerVertex) {
  const ShapeWithCurvature sphere = Icosphere(1, 1);
  const MeshTopology topology = BuildTopology(sphere.mesh);
  const CurvatureField field = ComputeCurvatureField(
      sphere.mesh, topology, BuildRegions(sphere.mesh, topology, 0));
  const std::string csv = CurvatureCsv(field);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "vertex,k1,k2,H,K,d1x,d1y,d1z,d2x,d2y,d2z,nx,ny,nz");
  int rows = 0;
  while (std::getline(lines, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(cells, cell, ',')) values.push_back(std::stod(cell));
    ASSERT_EQ(values.size(), 14u);
    EXPECT_EQ(values[0], rows);
    EXPECT_EQ(values[1], field.k1[rows]);  // exact: shortest round-trip text
    EXPECT_EQ(values[3], field.mean(rows));
    ++rows;
  }
  EXPECT_EQ(rows, sphere.mesh.num_vertices());
}

TEST(HistogramSvg, DrawsEverySeriesAndCountsClippedValues) {
  HistogramOptions options;
  options.bins = 4;
  options.low = 0;
  options.high = 4;
  options.title = "a & b";
  const std::string svg = HistogramSvg(
      {{"k1", {0.5, 1.5, 1.6, 9}, "red"}, {"k2", {-3, 3.5}, "blue"}}, options);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("a &amp; b"), std::string::npos);
  EXPECT_NE(svg.find(">k1<"), std::string::npos);
  EXPECT_NE(svg.find(">k2<"), std::string::npos);
  EXPECT_NE(svg.find("2 values outside the axis"), std::string::npos);
  options.log_counts = true;
  EXPECT_NE(HistogramSvg({{"k1", {1, 2}, "red"}}, options).find("log scale"),
            std::string::npos);
}

TEST(Png, RoundTrip) {
  RgbImage image;
  image.width = 3;
  image.height = 2;
  image.pixels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::string png = EncodePng(image);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const RgbImage back = DecodePng(png);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_THROW(DecodePng("not a png"), Error);
}

TEST(RenderMesh, ShowsTheColoredMeshOnTheBackground) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const std::vector<std::array<std::uint8_t, 3>> red(sphere.num_vertices(),
                                                     {200, 0, 0});
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  const RgbImage image = RenderMesh(sphere, red, options);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  // The middle faces the light: full red. A corner is background white.
  const std::uint8_t* middle = image.pixel(32, 24);
  EXPECT_NEAR(middle[0], 200, 3);
  EXPECT_EQ(middle[1], 0);
  const std::uint8_t* corner = image.pixel(0, 0);
  EXPECT_EQ(corner[0], 255);
  EXPECT_EQ(corner[1], 255);
  // Rim pixels are darker than the middle (shading).
  int rim = 0;
  for (int x = 0; x < 32; ++x)
    if (image.pixel(x, 24)[1] == 0 && image.pixel(x, 24)[0] < 150) ++rim;
  EXPECT_GT(rim, 0);
  EXPECT_THROW(RenderMesh(sphere, {}, options), InvalidInputError);
}

TEST(RenderMesh, AFrameGivesSeveralMeshesOneView) {
  const Mesh small = Icosphere(3, 1).mesh, large = Icosphere(3, 2).mesh;
  const std::vector<std::array<std::uint8_t, 3>> red(small.num_vertices(),
                                                     {200, 0, 0});
  auto width_on_middle_row = [&](const Mesh& mesh,
                                 const RenderOptions& options) {
    const RgbImage image = RenderMesh(mesh, red, options);
    int covered = 0;
    for (int x = 0; x < image.width; ++x)
      covered += image.pixel(x, image.height / 2)[1] != 255;
    return covered;
  };
  RenderOptions own;
  own.width = own.height = 100;
  // Each fitted to itself, the two spheres look the same.
  EXPECT_EQ(width_on_middle_row(small, own), width_on_middle_row(large, own));
  RenderOptions shared = own;
  FrameMeshes({&small, &large}, shared);
  EXPECT_NEAR(shared.frame_radius, 2 * std::sqrt(3.0), 1e-9);
  const int small_width = width_on_middle_row(small, shared),
            large_width = width_on_middle_row(large, shared);
  EXPECT_NEAR(2.0 * small_width / large_width, 1, 0.05);
}

}  // namespace
}  // namespace cdsp
