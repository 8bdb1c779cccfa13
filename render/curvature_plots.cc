#include "cdsp/render/curvature_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "cdsp/core/errors.h"
#include "cdsp/core/format.h"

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
    AppendNumber(static_cast<long long>(v), out);
    for (double value :
         {field.k1[v], field.k2[v], field.mean(v), field.gaussian(v)}) {
      out += ',';
      AppendNumber(value, out);
    }
    for (const Eigen::Vector3d* vector :
         {&field.d1[v], &field.d2[v], &field.normal[v]}) {
      for (int c = 0; c < 3; ++c) {
        out += ',';
        AppendNumber((*vector)[c], out);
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

namespace {

std::string N(double value) { return FormatNumber(value, 4); }

// The value axis: the options' range, or the data's (widened by one on
// each side when there is no data or a single value).
std::pair<double, double> HistogramRange(
    const std::vector<HistogramSeries>& series, const HistogramOptions& o) {
  if (o.low != o.high) return {o.low, o.high};
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& s : series) {
    for (double v : s.values) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (low < high) return {low, high};
  low = (low == low && std::isfinite(low)) ? low - 1 : -1;
  return {low, low + 2};
}

// The plot's frame: where a value and a count land, in SVG units.
struct HistogramFrame {
  double width = 720, height = 420, left = 70, right = 20, top = 40;
  double plot_w = width - left - right, plot_h = height - top - 50;
  double low, high, axis_max;
  bool log_counts;
  double x(double value) const {
    return left + plot_w * (value - low) / (high - low);
  }
  double y(double count) const {
    const double h = log_counts ? std::log10(count + 1) : count;
    return top + plot_h * (1 - h / axis_max);
  }
};

// One series' outline, filled, and its legend entry.
std::string SeriesSvg(const HistogramSeries& series,
                      const std::vector<double>& counts,
                      const HistogramFrame& f, std::size_t index) {
  const int bins = static_cast<int>(counts.size());
  const double range = f.high - f.low;
  std::string path = "M" + N(f.x(f.low)) + "," + N(f.y(0));
  for (int b = 0; b < bins; ++b) {
    const double y = f.y(counts[b]);
    path += " L" + N(f.x(f.low + range * b / bins)) + "," + N(y);
    path += " L" + N(f.x(f.low + range * (b + 1) / bins)) + "," + N(y);
  }
  path += " L" + N(f.x(f.high)) + "," + N(f.y(0));
  return "<path d=\"" + path + "\" fill=\"" + series.color +
         "\" fill-opacity=\"0.25\" stroke=\"" + series.color +
         "\" stroke-width=\"1.5\"/>\n" + "<rect x=\"" +
         N(f.width - f.right - 120) + "\" y=\"" + N(f.top + 8 + 18 * index) +
         "\" width=\"12\" height=\"12\" fill=\"" + series.color + "\"/>\n" +
         "<text x=\"" + N(f.width - f.right - 102) + "\" y=\"" +
         N(f.top + 18 + 18 * index) + "\">" + Escape(series.name) + "</text>\n";
}

// The axes with their ticks and labels, and a note on `clipped` values.
std::string AxesSvg(const HistogramFrame& f, const HistogramOptions& o,
                    int clipped) {
  const double bottom = f.top + f.plot_h;
  std::string svg = "<path d=\"M" + N(f.left) + "," + N(f.top) + " V" +
                    N(bottom) + " H" + N(f.left + f.plot_w) +
                    "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double value : NiceTicks(f.low, f.high, 6)) {
    const double x = f.x(value);
    svg += "<line x1=\"" + N(x) + "\" y1=\"" + N(bottom) + "\" x2=\"" + N(x) +
           "\" y2=\"" + N(bottom + 5) + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + N(x) + "\" y=\"" + N(bottom + 19) +
           "\" text-anchor=\"middle\">" + N(value) + "</text>\n";
  }
  std::vector<std::pair<double, double>> ticks;  // (count + 1 or count, label)
  if (o.log_counts) {
    for (int t = 0; t <= static_cast<int>(f.axis_max); ++t)
      ticks.push_back({std::pow(10.0, t) - 1, std::pow(10.0, t)});
  } else {
    for (double c : NiceTicks(0, f.axis_max, 4)) ticks.push_back({c, c});
  }
  for (const auto& [count, label] : ticks) {
    const double y = f.y(count);
    svg += "<line x1=\"" + N(f.left - 5) + "\" y1=\"" + N(y) + "\" x2=\"" +
           N(f.left) + "\" y2=\"" + N(y) + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + N(f.left - 8) + "\" y=\"" + N(y + 4) +
           "\" text-anchor=\"end\">" + N(label) + "</text>\n";
  }
  if (clipped > 0) {
    svg += "<text x=\"" + N(f.left + 6) + "\" y=\"" + N(f.top + 14) +
           "\" fill=\"#555\">" + N(clipped) +
           " values outside the axis are counted in the end bins</text>\n";
  }
  svg += "<text x=\"" + N(f.left + f.plot_w / 2) + "\" y=\"" +
         N(f.height - 10) + "\" text-anchor=\"middle\">" +
         Escape(o.value_label) + "</text>\n";
  svg += "<text transform=\"translate(16," + N(f.top + f.plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" +
         std::string(o.log_counts ? "vertices (log scale, count + 1)"
                                  : "vertices") +
         "</text>\n";
  return svg;
}

}  // namespace

std::string HistogramSvg(const std::vector<HistogramSeries>& series,
                         const HistogramOptions& options) {
  if (options.bins < 1)
    throw InvalidInputError("a histogram needs at least one bin");
  const auto [low, high] = HistogramRange(series, options);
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
  HistogramFrame f;
  f.low = low;
  f.high = high;
  f.log_counts = options.log_counts;
  f.axis_max =
      options.log_counts ? std::ceil(std::log10(largest + 1)) : largest;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    N(f.width) + "\" height=\"" + N(f.height) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!options.title.empty())
    svg += "<text x=\"" + N(f.width / 2) +
           "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" +
           Escape(options.title) + "</text>\n";
  for (std::size_t s = 0; s < series.size(); ++s)
    svg += SeriesSvg(series[s], counts[s], f, s);
  svg += AxesSvg(f, options, clipped);
  return svg + "</svg>\n";
}

}  // namespace cdsp
