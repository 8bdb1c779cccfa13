// cdsp_curvature: principal curvatures of a mesh at one scale, as a table,
// a colored mesh, a picture and a histogram.
//
//   cdsp_curvature --input=MESH [--scale=S | --radius=R] [--out=DIR]
//
// Writes, into DIR (default: the current folder), with NAME the input's
// file name without extension:
//   NAME_curvature.csv   vertex,k1,k2,H,K, both directions and the normal
//   NAME_curvature.ply   the mesh colored by --plot, with k1, k2, H, K as
//                        vertex properties
//   NAME_curvature.png   a rendering of that plot (--png=false to skip)
//   NAME_histogram.svg   histogram of κ1 and κ2 (--histogram_log for a
//                        log-scale count axis)
// and prints min, percentiles and max of each curvature. All files are
// written together at the end, or none.
#include <gflags/gflags.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/file_access.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"
#include "cli/program_support.h"

DEFINE_string(input, "", "Mesh to analyse (.obj, .off, .ply, .stl).");
DEFINE_double(
    scale, 0,
    "Region radius as a multiple of the mesh's average one-ring radius "
    "(0: the smallest scale, the barycentric cell; the paper's coarse "
    "scale is 4).");
DEFINE_double(radius, 0, "Region radius in mesh units (instead of --scale).");
DEFINE_string(out, ".", "Folder for the output files (must exist).");
// The curvature options the reconstruction has too, with the same defaults
// and help.
DEFINE_string(principal_rule, cdsp::NameOf(cdsp::PrincipalRule::kTangentPlane),
              cdsp::kPrincipalRuleHelp);
DEFINE_string(region_reach, cdsp::NameOf(cdsp::RegionReach::kEuclidean),
              cdsp::kRegionReachHelp);
DEFINE_string(plot, "mean", "What the colors show: k1, k2, mean or gaussian.");
DEFINE_double(range, 0,
              "Half-width of the symmetric color range; 0: the --percentile-th "
              "percentile of the plotted quantity's magnitude.");
DEFINE_double(percentile, 95,
              "Percentile that sets the color range (see --range).");
DEFINE_bool(png, true, "Render the plot to a PNG image.");
DEFINE_int32(width, 800, "PNG width in pixels.");
DEFINE_int32(height, 800, "PNG height in pixels.");
DEFINE_double(azimuth, 0, "View: turn about the vertical (y) axis, degrees.");
DEFINE_double(elevation, 0,
              "View: then turn about the horizontal (x) axis, degrees.");
DEFINE_int32(histogram_bins, 80, "Histogram bins.");
DEFINE_bool(histogram_log, false, "Log-scale count axis for the histogram.");

namespace cdsp {
namespace {

void PrintSummary(const char* name, const std::vector<double>& values) {
  std::printf(
      "  %-3s min %10.4g  p5 %10.4g  p50 %10.4g  p95 %10.4g  max %10.4g\n",
      name, Percentile(values, 0), Percentile(values, 5),
      Percentile(values, 50), Percentile(values, 95), Percentile(values, 100));
}

// The flags' problems: "" when none stops the program before it starts.
std::string UsageProblem() {
  if (FLAGS_input.empty()) return "--input=MESH is required";
  if (FLAGS_scale != 0 && FLAGS_radius != 0)
    return "give --scale or --radius, not both";
  return "";
}

void CheckValues() {
  for (double value : {FLAGS_scale, FLAGS_radius})
    if (!(value >= 0) || !std::isfinite(value))
      throw InvalidInputError(
          "--scale and --radius must be finite numbers, not negative");
  if (FLAGS_plot != "k1" && FLAGS_plot != "k2" && FLAGS_plot != "mean" &&
      FLAGS_plot != "gaussian")
    throw InvalidInputError("--plot must be k1, k2, mean or gaussian, not '" +
                            FLAGS_plot + "'");
  if (!(FLAGS_range >= 0) || !std::isfinite(FLAGS_range))
    throw InvalidInputError("--range must be a finite number, not negative");
  RequireWritableFolder(FLAGS_out);  // before the work, not after
  if (!(FLAGS_percentile > 0 && FLAGS_percentile <= 100))
    throw InvalidInputError("--percentile must be in (0, 100]");
}

// The --plot quantity at vertex v.
double Plotted(const CurvatureField& field, int v) {
  return FLAGS_plot == "k1"     ? field.k1[v]
         : FLAGS_plot == "k2"   ? field.k2[v]
         : FLAGS_plot == "mean" ? field.mean(v)
                                : field.gaussian(v);
}

// Prints the summary of the vertices that have a region (unreferenced ones
// have none) and returns their κ1 and κ2.
std::pair<std::vector<double>, std::vector<double>> Summarise(
    const CurvatureField& field) {
  std::vector<double> k1, k2, mean, gaussian;
  for (int v = 0; v < field.size(); ++v) {
    if (field.area[v] == 0) continue;
    k1.push_back(field.k1[v]);
    k2.push_back(field.k2[v]);
    mean.push_back(field.mean(v));
    gaussian.push_back(field.gaussian(v));
  }
  PrintSummary("k1", k1);
  PrintSummary("k2", k2);
  PrintSummary("H", mean);
  PrintSummary("K", gaussian);
  return {k1, k2};
}

// --range, or the --percentile-th percentile of |plotted| over the vertices
// with a region.
double ColorRange(const CurvatureField& field) {
  if (FLAGS_range > 0) return FLAGS_range;
  std::vector<double> magnitudes;
  for (int v = 0; v < field.size(); ++v)
    if (field.area[v] != 0) magnitudes.push_back(std::abs(Plotted(field, v)));
  const double range =
      magnitudes.empty() ? 0 : Percentile(magnitudes, FLAGS_percentile);
  return range > 0 ? range : 1;  // a flat mesh: every value is 0
}

// The coloured PLY with κ1, κ2, H, K per vertex, and the rendering.
void AddColoredMesh(const Mesh& mesh, const CurvatureField& field,
                    const std::string& stem, std::vector<FileContent>& files) {
  const double half_range = ColorRange(field);
  std::printf("  colors: %s in [%.4g, %.4g]\n", FLAGS_plot.c_str(), -half_range,
              half_range);
  std::vector<double> plotted(field.size());
  for (int v = 0; v < field.size(); ++v) plotted[v] = Plotted(field, v);
  VertexAttributes attributes;
  attributes.colors = DivergingColors(plotted, half_range);
  attributes.scalars = {
      {"k1", field.k1}, {"k2", field.k2}, {"H", {}}, {"K", {}}};
  for (int v = 0; v < field.size(); ++v) {
    attributes.scalars[2].values.push_back(field.mean(v));
    attributes.scalars[3].values.push_back(field.gaussian(v));
  }
  WriteOptions binary;
  binary.binary = true;
  files.push_back(
      {stem + "_curvature.ply",
       MeshFileContent(stem + "_curvature.ply", mesh, binary, &attributes)});
  if (!FLAGS_png) return;
  RenderOptions view;
  view.width = FLAGS_width;
  view.height = FLAGS_height;
  view.azimuth_degrees = FLAGS_azimuth;
  view.elevation_degrees = FLAGS_elevation;
  files.push_back({stem + "_curvature.png",
                   EncodePng(RenderMesh(mesh, attributes.colors, view))});
}

int Analyse() {
  const std::string usage = UsageProblem();
  if (!usage.empty()) {
    std::fprintf(stderr, "cdsp_curvature: error: %s\n", usage.c_str());
    return program::kExitUsage;
  }
  CheckValues();
  const PrincipalRule rule =
      ParseName<PrincipalRule>(FLAGS_principal_rule, "--principal_rule");
  const RegionReach reach =
      ParseName<RegionReach>(FLAGS_region_reach, "--region_reach");
  const Mesh mesh = ReadMesh(FLAGS_input);
  const MeshTopology topology = BuildTopology(mesh);
  const double one_ring = AverageOneRingRadius(mesh, topology);
  const double radius =
      FLAGS_radius > 0 ? FLAGS_radius : FLAGS_scale * one_ring;
  const CurvatureField field = ComputeCurvatureField(
      mesh, topology, BuildRegions(mesh, topology, radius, reach), rule);
  std::printf(
      "%s: %d vertices, average one-ring radius %.6g, region radius %.6g%s\n",
      FLAGS_input.c_str(), mesh.num_vertices(), one_ring, radius,
      radius == 0 ? " (smallest scale)" : "");
  const auto [k1, k2] = Summarise(field);

  const std::string stem = FLAGS_out + "/" + program::FileStem(FLAGS_input);
  std::vector<FileContent> files;
  files.push_back({stem + "_curvature.csv", CurvatureCsv(field)});
  AddColoredMesh(mesh, field, stem, files);
  HistogramOptions histogram;
  histogram.bins = FLAGS_histogram_bins;
  histogram.log_counts = FLAGS_histogram_log;
  histogram.low = Percentile(k2, 0.5);
  histogram.high = Percentile(k1, 99.5);
  histogram.title = program::FileStem(FLAGS_input) + ": principal curvatures";
  files.push_back({stem + "_histogram.svg",
                   HistogramSvg({{"k1", k1, "#b40426"}, {"k2", k2, "#3b4cc0"}},
                                histogram)});
  program::WriteOutputs(files);
  for (const FileContent& file : files)
    std::printf("  wrote %s\n", file.path.c_str());
  return program::kExitOk;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  cdsp::program::ParseCommandLine(
      "Computes the principal curvatures of a mesh and writes a table, a "
      "colored mesh, a rendering and a histogram.\n"
      "Usage: cdsp_curvature --input=MESH [--scale=S | --radius=R] [--out=DIR]",
      &argc, &argv);
  cdsp::program::interrupts::Install("cdsp_curvature",
                                     0);  // nothing to wait for
  return cdsp::program::RunProgram("cdsp_curvature", cdsp::Analyse);
}
