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

}  // namespace
}  // namespace cdsp
