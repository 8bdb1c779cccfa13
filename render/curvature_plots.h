#ifndef CDSP_RENDER_CURVATURE_PLOTS_H_
#define CDSP_RENDER_CURVATURE_PLOTS_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cdsp/core/statistics.h"
#include "cdsp/curvature/curvature_field.h"

namespace cdsp {

/// A diverging colormap (Moreland's cool-warm): blue at −1, light grey at
/// 0, red at +1; `t` is clamped to [−1, 1].
std::array<std::uint8_t, 3> DivergingColor(double t);

/// One color per value, value / half_range mapped by DivergingColor.
std::vector<std::array<std::uint8_t, 3>> DivergingColors(
    const std::vector<double>& values, double half_range);

/// The per-vertex table: a header
/// `vertex,k1,k2,H,K,d1x,d1y,d1z,d2x,d2y,d2z,nx,ny,nz` and one row per vertex,
/// numbers in shortest round-trip form.
std::string CurvatureCsv(const CurvatureField& field);

/// One data set of a histogram.
struct HistogramSeries {
  std::string name;
  std::vector<double> values;
  std::string color;  ///< an SVG color
};

struct HistogramOptions {
  int bins = 80;
  double low =
      0;  ///< the value axis; values outside are counted in the end bins
  double high = 0;          ///< (low == high: the data's range)
  bool log_counts = false;  ///< a log10 count axis (the paper's Figure 7)
  std::string title;
  std::string value_label = "curvature";
};

/// An SVG histogram of several series over the same bins, drawn as outlined
/// step curves with axes, ticks and a legend.
std::string HistogramSvg(const std::vector<HistogramSeries>& series,
                         const HistogramOptions& options);

}  // namespace cdsp

#endif  // CDSP_RENDER_CURVATURE_PLOTS_H_
