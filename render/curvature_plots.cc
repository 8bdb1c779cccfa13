#include "cdsp/render/curvature_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"
#include "cdsp/io/mesh_formats.h"

namespace cdsp {

std::array<std::uint8_t, 3> DivergingColor(double t) {
  // Moreland's cool-warm map at t = −1, −0.5, 0, 0.5, 1.
  static const double kStops[5][3] = {{59, 76, 192},
                                      {141, 176, 254},
                                      {221, 221, 221},
                                      {244, 154, 123},
                                      {180, 4, 38}};
  if (!(t == t)) t = 0;  // NaN: neutral
  t = std::clamp(t, -1.0, 1.0);
  const double position = (t + 1) * 2;  // 0 .. 4
  const int stop = std::min(3, static_cast<int>(position));
  const double w = position - stop;
  std::array<std::uint8_t, 3> color;
  for (int c = 0; c < 3; ++c)
    color[c] = static_cast<std::uint8_t>(
        std::lround((1 - w) * kStops[stop][c] + w * kStops[stop + 1][c]));
  return color;
}

std::vector<std::array<std::uint8_t, 3>> DivergingColors(
    const std::vector<double>& values, double half_range) {
  if (!(half_range > 0))
    throw InvalidInputError("the color range must be positive");
  std::vector<std::array<std::uint8_t, 3>> colors;
  colors.reserve(values.size());
  for (double value : values)
    colors.push_back(DivergingColor(value / half_range));
  return colors;
}

std::string CurvatureCsv(const CurvatureField& field) {
  std::string out = "vertex,k1,k2,H,K,d1x,d1y,d1z,d2x,d2y,d2z,nx,ny,nz\n";
  for (int v = 0; v < field.size(); ++v) {
    internal::AppendNumber(static_cast<long long>(v), out);
    for (double value :
         {field.k1[v], field.k2[v], field.mean(v), field.gaussian(v)}) {
      out += ',';
      internal::AppendNumber(value, out);
    }
    for (const Eigen::Vector3d* vector :
         {&field.d1[v], &field.d2[v], &field.normal[v]}) {
      for (int c = 0; c < 3; ++c) {
        out += ',';
        internal::AppendNumber((*vector)[c], out);
      }
    }
    out += '\n';
  }
  return out;
}

namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// Round tick values (1, 2 or 5 times a power of ten apart) within [low, high].
std::vector<double> NiceTicks(double low, double high, int wanted) {
  const double raw = (high - low) / wanted;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * step;
       t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

}  // namespace

std::string HistogramSvg(const std::vector<HistogramSeries>& series,
                         const HistogramOptions& options) {
  if (options.bins < 1)
    throw InvalidInputError("a histogram needs at least one bin");
  double low = options.low, high = options.high;
  if (low == high) {
    low = std::numeric_limits<double>::infinity();
    high = -low;
    for (const auto& s : series) {
      for (double v : s.values) {
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
    if (!(low < high)) {  // no data, or one value
      low = (low == low && std::isfinite(low)) ? low - 1 : -1;
      high = low + 2;
    }
  }
  std::vector<std::vector<double>> counts;
  double largest = 1;
  int clipped = 0;
  for (const auto& s : series) {
    std::vector<double> bins(options.bins, 0);
    for (double v : s.values) {
      if (!(v == v)) continue;
      clipped += v < low || v > high;
      const int bin =
          std::clamp(static_cast<int>((v - low) / (high - low) * options.bins),
                     0, options.bins - 1);
      ++bins[bin];
    }
    for (double c : bins) largest = std::max(largest, c);
    counts.push_back(std::move(bins));
  }
  // Plot area.
  const double width = 720, height = 420, left = 70, right = 20, top = 40,
               bottom = 50;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  const double axis_max =
      options.log_counts ? std::ceil(std::log10(largest + 1)) : largest;
  auto y_of = [&](double count) {
    const double h = options.log_counts ? std::log10(count + 1) : count;
    return top + plot_h * (1 - h / axis_max);
  };
  auto x_of = [&](double value) {
    return left + plot_w * (value - low) / (high - low);
  };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    FormatNumber(width, 4) + "\" height=\"" + FormatNumber(height, 4) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!options.title.empty())
    svg += "<text x=\"" + FormatNumber(width / 2, 4) +
           "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" +
           Escape(options.title) + "</text>\n";
  for (std::size_t s = 0; s < series.size(); ++s) {
    std::string path = "M" + FormatNumber(x_of(low), 4) + "," + FormatNumber(y_of(0), 4);
    for (int b = 0; b < options.bins; ++b) {
      const double y = y_of(counts[s][b]);
      path += " L" + FormatNumber(x_of(low + (high - low) * b / options.bins), 4) + "," +
              FormatNumber(y, 4);
      path += " L" + FormatNumber(x_of(low + (high - low) * (b + 1) / options.bins), 4) +
              "," + FormatNumber(y, 4);
    }
    path += " L" + FormatNumber(x_of(high), 4) + "," + FormatNumber(y_of(0), 4);
    svg += "<path d=\"" + path + "\" fill=\"" + series[s].color +
           "\" fill-opacity=\"0.25\" stroke=\"" + series[s].color +
           "\" stroke-width=\"1.5\"/>\n";
    svg += "<rect x=\"" + FormatNumber(width - right - 120, 4) + "\" y=\"" +
           FormatNumber(top + 8 + 18 * s, 4) + "\" width=\"12\" height=\"12\" fill=\"" +
           series[s].color + "\"/>\n";
    svg += "<text x=\"" + FormatNumber(width - right - 102, 4) + "\" y=\"" +
           FormatNumber(top + 18 + 18 * s, 4) + "\">" + Escape(series[s].name) +
           "</text>\n";
  }
  // Axes and ticks.
  svg += "<path d=\"M" + FormatNumber(left, 4) + "," + FormatNumber(top, 4) + " V" +
         FormatNumber(top + plot_h, 4) + " H" + FormatNumber(left + plot_w, 4) +
         "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double value : NiceTicks(low, high, 6)) {
    const double x = x_of(value);
    svg += "<line x1=\"" + FormatNumber(x, 4) + "\" y1=\"" + FormatNumber(top + plot_h, 4) +
           "\" x2=\"" + FormatNumber(x, 4) + "\" y2=\"" + FormatNumber(top + plot_h + 5, 4) +
           "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + FormatNumber(x, 4) + "\" y=\"" + FormatNumber(top + plot_h + 19, 4) +
           "\" text-anchor=\"middle\">" + FormatNumber(value, 4) + "</text>\n";
  }
  const std::vector<double> count_ticks =
      options.log_counts ? std::vector<double>() : NiceTicks(0, axis_max, 4);
  const int log_ticks = options.log_counts ? static_cast<int>(axis_max) : -1;
  std::vector<std::pair<double, double>> ticks;  // (count + 1 or count, label)
  for (int t = 0; t <= log_ticks; ++t)
    ticks.push_back({std::pow(10.0, t) - 1, std::pow(10.0, t)});
  for (double c : count_ticks) ticks.push_back({c, c});
  for (const auto& [count, label] : ticks) {
    const double y = y_of(count);
    svg += "<line x1=\"" + FormatNumber(left - 5, 4) + "\" y1=\"" + FormatNumber(y, 4) +
           "\" x2=\"" + FormatNumber(left, 4) + "\" y2=\"" + FormatNumber(y, 4) +
           "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + FormatNumber(left - 8, 4) + "\" y=\"" + FormatNumber(y + 4, 4) +
           "\" text-anchor=\"end\">" + FormatNumber(label, 4) + "</text>\n";
  }
  if (clipped > 0) {
    svg += "<text x=\"" + FormatNumber(left + 6, 4) + "\" y=\"" + FormatNumber(top + 14, 4) +
           "\" fill=\"#555\">" + FormatNumber(clipped, 4) +
           " values outside the axis are counted in the end bins</text>\n";
  }
  svg += "<text x=\"" + FormatNumber(left + plot_w / 2, 4) + "\" y=\"" +
         FormatNumber(height - 10, 4) + "\" text-anchor=\"middle\">" +
         Escape(options.value_label) + "</text>\n";
  svg += "<text transform=\"translate(16," + FormatNumber(top + plot_h / 2, 4) +
         ") rotate(-90)\" text-anchor=\"middle\">" +
         std::string(options.log_counts ? "vertices (log scale, count + 1)"
                                        : "vertices") +
         "</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace cdsp
