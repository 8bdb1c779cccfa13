// The Python module `cdsp`: numpy arrays in and out, a thin layer over the
// library (docs/python.md). Every array is checked before any work; cdsp's
// errors become Python's (ValueError, OSError, MemoryError, RuntimeError).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "cdsp/cgal/isotropic_remeshing.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/core/shape_sanity.h"
#include "cdsp/core/vertex_selection.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/edit_table.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/file_access.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_validation.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/edit_figure.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"
#include "cdsp/solver/edit_spec.h"
#include "cdsp/solver/option_table.h"
#include "cdsp/solver/reconstruction.h"
#include "cdsp/solver/report_json.h"
#include "cdsp/web/viewer_page.h"

namespace py = pybind11;

namespace cdsp::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style>;

// An (n, 3) array of `kind` ('f': real numbers, 'i': integers) as a flat
// vector, or ValueError naming `what`.
template <typename T>
std::vector<T> Rows3(const py::array& array, const char* what, bool integer) {
  const char kind = array.dtype().kind();
  const bool ok_kind = integer ? (kind == 'i' || kind == 'u')
                               : (kind == 'f' || kind == 'i' || kind == 'u');
  if (!ok_kind)
    throw py::value_error(std::string(what) + " must be an array of " +
                          (integer ? "integers" : "real numbers") +
                          ", not of dtype " +
                          std::string(py::str(array.dtype())));
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw py::value_error(std::string(what) + " must have shape (n, 3), not " +
                          std::string(py::str(py::cast(std::vector<py::ssize_t>(
                              array.shape(), array.shape() + array.ndim())))));
  const auto converted =
      py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(array);
  return std::vector<T>(converted.data(), converted.data() + converted.size());
}

// The mesh of V and F, checked: finite coordinates, indices in range, and
// everything ValidateMesh requires.
Mesh MeshOf(const py::array& vertices, const py::array& faces) {
  Mesh mesh;
  mesh.positions = Rows3<double>(vertices, "V", false);
  for (double x : mesh.positions)
    if (!std::isfinite(x))
      throw py::value_error("V must hold finite coordinates only");
  const std::vector<long long> indices = Rows3<long long>(faces, "F", true);
  const long long n = static_cast<long long>(mesh.num_vertices());
  for (std::size_t k = 0; k < indices.size(); k += 3) {
    for (int c = 0; c < 3; ++c)
      if (indices[k + c] < 0 || indices[k + c] >= n)
        throw py::value_error(
            "F[" + std::to_string(k / 3) + "] refers to vertex " +
            std::to_string(indices[k + c]) + " of " + std::to_string(n));
    mesh.faces.push_back({static_cast<int>(indices[k]),
                          static_cast<int>(indices[k + 1]),
                          static_cast<int>(indices[k + 2])});
  }
  const MeshValidation validation = ValidateMesh(mesh);
  if (!validation.ok()) throw InvalidMeshError("mesh", validation.problems);
  return mesh;
}

Doubles Array(const std::vector<double>& values) {
  Doubles array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

Doubles Array(const std::vector<Eigen::Vector3d>& rows) {
  Doubles array({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  for (std::size_t v = 0; v < rows.size(); ++v)
    for (int c = 0; c < 3; ++c) array.mutable_at(v, c) = rows[v][c];
  return array;
}

py::tuple MeshArrays(const Mesh& mesh) {
  Doubles vertices(
      {static_cast<py::ssize_t>(mesh.num_vertices()), py::ssize_t{3}});
  std::copy(mesh.positions.begin(), mesh.positions.end(),
            vertices.mutable_data());
  py::array_t<int> faces(
      {static_cast<py::ssize_t>(mesh.num_faces()), py::ssize_t{3}});
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) faces.mutable_at(f, c) = mesh.faces[f][c];
  return py::make_tuple(vertices, faces);
}

py::array AsArray(const py::object& object, const char* what) {
  py::array array = py::array::ensure(object);
  if (!array) throw py::value_error(std::string(what) + " must be an array");
  return array;
}

// A per-vertex array of `n` values, or ValueError naming `what`.
std::vector<double> PerVertex(const py::array& array, py::ssize_t n,
                              const char* what) {
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(std::string(what) + " must hold real numbers");
  if (array.ndim() != 1 || array.shape(0) != n)
    throw py::value_error(std::string(what) + " must have shape (" +
                          std::to_string(n) + ",), one value per vertex");
  const auto converted =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          array);
  return std::vector<double>(converted.data(),
                             converted.data() + converted.size());
}

std::vector<bool> PerVertexFlags(const py::array& array, py::ssize_t n,
                                 const char* what) {
  if (array.dtype().kind() != 'b')
    throw py::value_error(std::string(what) +
                          " must be an array of booleans, one per vertex");
  if (array.ndim() != 1 || array.shape(0) != n)
    throw py::value_error(std::string(what) + " must have shape (" +
                          std::to_string(n) + ",)");
  const auto flags = py::array_t<bool, py::array::c_style>::ensure(array);
  return std::vector<bool>(flags.data(), flags.data() + flags.size());
}

// Principal curvatures with the mesh they belong to (for edits).
struct Curvatures {
  Mesh mesh;
  double radius = 0;
  PrincipalRule rule = PrincipalRule::kTangentPlane;
  RegionReach reach = RegionReach::kEuclidean;
  CurvatureField field;
};

double RadiusOf(const Mesh& mesh, double scale, const py::object& radius) {
  if (!radius.is_none()) {
    const double r = radius.cast<double>();
    if (!(r >= 0) || !std::isfinite(r))
      throw py::value_error("radius must be a finite number >= 0");
    return r;
  }
  if (!(scale >= 0) || !std::isfinite(scale))
    throw py::value_error("scale must be a finite number >= 0");
  return scale * AverageOneRingRadius(mesh, BuildTopology(mesh));
}

Curvatures PyPrincipalCurvatures(const py::array& vertices,
                                 const py::array& faces, double scale,
                                 const py::object& radius,
                                 const std::string& rule,
                                 const std::string& reach) {
  Curvatures c;
  c.mesh = MeshOf(vertices, faces);
  c.rule = ParseName<PrincipalRule>(rule, "rule");
  c.reach = ParseName<RegionReach>(reach, "reach");
  c.radius = RadiusOf(c.mesh, scale, radius);
  const MeshTopology topology = BuildTopology(c.mesh);
  c.field = ComputeCurvatureField(
      c.mesh, topology, BuildRegions(c.mesh, topology, c.radius, c.reach),
      c.rule);
  return c;
}

py::tuple PyEdit(const Curvatures& c, const std::string& name,
                 const std::string& which, const py::object& region,
                 const py::kwargs& parameters) {
  EditRequest request;
  request.name = name;
  request.which = ParseName<Which>(which, "which");
  for (const auto& [key, value] : parameters)
    request.values[py::str(key)] = value.cast<double>();
  if (!region.is_none())
    request.selection = PerVertexFlags(region, c.mesh.num_vertices(), "region");
  const MeshTopology topology = BuildTopology(c.mesh);
  TargetField targets = TargetsFromField(c.field);
  ApplyEdit(request,
            {c.mesh, topology, AverageOneRingRadius(c.mesh, topology), c.rule,
             c.reach},
            targets);
  return py::make_tuple(Array(targets.k1), Array(targets.k2));
}

// The targets of an edit spec (solver/edit_spec.h) as (k1, k2, radius)
// triples, NaN where a vertex has no target: reconstruct's first scale and
// its more_scales.
py::list PyTargetsFromSpec(const py::array& vertices, const py::array& faces,
                           const std::string& spec, const std::string& rule,
                           const std::string& reach,
                           const std::string& source) {
  const Mesh mesh = MeshOf(vertices, faces);
  const MeshTopology topology = BuildTopology(mesh);
  const MultiScaleTargets targets =
      TargetsFromSpec(spec,
                      {mesh, topology, AverageOneRingRadius(mesh, topology),
                       ParseName<PrincipalRule>(rule, "rule"),
                       ParseName<RegionReach>(reach, "reach")},
                      source);
  py::list scales;
  for (const TargetField& t : targets) {
    std::vector<double> k1 = t.k1, k2 = t.k2;
    for (int v = 0; v < t.size(); ++v) {
      if (!(t.mask[v] & kTargetK1)) k1[v] = std::nan("");
      if (!(t.mask[v] & kTargetK2)) k2[v] = std::nan("");
    }
    scales.append(py::make_tuple(Array(k1), Array(k2), t.radius));
  }
  return scales;
}

// Python's values as JSON, for OptionsFromJson.
nlohmann::json OptionsJson(const py::kwargs& options) {
  nlohmann::json changes = nlohmann::json::object();
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value))
      changes[name] = value.cast<bool>();
    else if (py::isinstance<py::int_>(value))
      changes[name] = value.cast<long long>();
    else if (py::isinstance<py::float_>(value))
      changes[name] = value.cast<double>();
    else if (py::isinstance<py::str>(value))
      changes[name] = value.cast<std::string>();
    else
      throw py::value_error("option " + name +
                            " must be a bool, a number or a name");
  }
  return changes;
}

// Targets κ̂1, κ̂2 at `radius`; NaN where a vertex has no target.
TargetField TargetsOf(const Mesh& mesh, const py::object& k1,
                      const py::object& k2, double radius) {
  TargetField t;
  t.radius = radius;
  t.k1 = PerVertex(AsArray(k1, "k1"), mesh.num_vertices(), "k1");
  t.k2 = PerVertex(AsArray(k2, "k2"), mesh.num_vertices(), "k2");
  t.mask.assign(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    for (const auto& [values, bit] :
         {std::pair{&t.k1, kTargetK1}, std::pair{&t.k2, kTargetK2}}) {
      const double x = (*values)[v];
      if (std::isinf(x))
        throw py::value_error("targets must be finite or NaN (no target)");
      if (!std::isnan(x))
        t.mask[v] |= bit;
      else
        (*values)[v] = 0;
    }
  }
  return t;
}

// The target fields: (k1, k2) at `scale` or `radius`, then every entry of
// `more` as (k1, k2, radius).
MultiScaleTargets AllTargets(const Mesh& mesh, const py::object& k1,
                             const py::object& k2, double scale,
                             const py::object& radius, const py::object& more) {
  MultiScaleTargets targets;
  if (k1.is_none() != k2.is_none())
    throw py::value_error("give both k1 and k2, or neither");
  if (!k1.is_none())
    targets.push_back(TargetsOf(mesh, k1, k2, RadiusOf(mesh, scale, radius)));
  if (!more.is_none()) {
    for (const py::handle entry : more) {
      const py::tuple t = py::reinterpret_borrow<py::object>(entry);
      if (t.size() != 3)
        throw py::value_error("more_scales holds (k1, k2, radius) triples");
      targets.push_back(TargetsOf(mesh, t[0], t[1], RadiusOf(mesh, 0, t[2])));
    }
  }
  if (targets.empty()) throw py::value_error("no targets: give k1 and k2");
  return targets;
}

py::tuple PyReconstruct(const py::array& vertices, const py::array& faces,
                        const py::object& k1, const py::object& k2,
                        const py::object& fixed, double scale,
                        const py::object& radius, const py::object& more,
                        const py::object& progress,
                        const py::kwargs& option_values) {
  const Mesh mesh = MeshOf(vertices, faces);
  ReconstructionOptions options = OptionsFromJson(OptionsJson(option_values));
  const MultiScaleTargets targets =
      AllTargets(mesh, k1, k2, scale, radius, more);
  const std::vector<bool> fixed_vertices =
      fixed.is_none() ? std::vector<bool>(mesh.num_vertices(), false)
                      : PerVertexFlags(fixed, mesh.num_vertices(), "fixed");
  // Python runs again only inside the callbacks; a KeyboardInterrupt or an
  // exception in `progress` stops the solve at its next iteration and is
  // raised afterwards.
  std::exception_ptr stopped;
  options.interrupted = [&stopped] {
    py::gil_scoped_acquire gil;
    if (!stopped && PyErr_CheckSignals() != 0)
      stopped = std::make_exception_ptr(py::error_already_set());
    return static_cast<bool>(stopped);
  };
  if (!progress.is_none()) {
    options.progress = [&progress, &stopped](const ProgressEvent& e) {
      py::gil_scoped_acquire gil;
      if (stopped) return;
      py::dict event;
      event["outer"] = e.outer;
      event["outer_iteration"] = e.outer_iteration;
      event["lm_iteration"] = e.lm_iteration;
      event["cost"] = e.cost;
      event["sigma"] = e.sigma;
      event["seconds"] = e.seconds;
      event["level"] = e.level;
      event["levels"] = e.levels;
      event["level_vertices"] = e.level_vertices;
      event["seconds_left"] = e.seconds_left;
      try {
        progress(event);
      } catch (py::error_already_set&) {
        stopped = std::current_exception();
      }
    };
  }
  ReconstructionResult result;
  {
    py::gil_scoped_release release;
    result = cdsp::Reconstruct(mesh, targets, fixed_vertices, options);
  }
  if (stopped) std::rethrow_exception(stopped);
  const py::object loads = py::module_::import("json").attr("loads");
  const py::object report = loads(ReportToJson(result.report).dump());
  if (!result.report.shortfall.empty())
    py::module_::import("warnings")
        .attr("warn")("the solve fell short: " + result.report.shortfall,
                      py::module_::import("builtins").attr("RuntimeWarning"));
  return py::make_tuple(MeshArrays(result.mesh)[0], report);
}

// A shaded picture (h, w, 3) uint8: gray, or `field` on the diverging
// colormap over ±half_range (0: its 95th percentile of magnitudes).
py::array_t<std::uint8_t> PyRender(const py::array& vertices,
                                   const py::array& faces,
                                   const py::object& field, double half_range,
                                   int width, int height, double azimuth,
                                   double elevation) {
  const Mesh mesh = MeshOf(vertices, faces);
  std::vector<std::array<std::uint8_t, 3>> colors(mesh.num_vertices(),
                                                  {200, 200, 200});
  if (!field.is_none()) {
    const std::vector<double> values =
        PerVertex(field, mesh.num_vertices(), "field");
    if (!(half_range > 0)) half_range = FieldRange(values);
    colors = DivergingColors(values, half_range);
  }
  RenderOptions view;
  view.width = width;
  view.height = height;
  view.azimuth_degrees = azimuth;
  view.elevation_degrees = elevation;
  RgbImage image;
  {
    py::gil_scoped_release release;
    image = RenderMesh(mesh, colors, view);
  }
  py::array_t<std::uint8_t> pixels(
      {py::ssize_t{image.height}, py::ssize_t{image.width}, py::ssize_t{3}});
  std::copy(image.pixels.begin(), image.pixels.end(), pixels.mutable_data());
  return pixels;
}

void PyWritePng(const std::string& path, const py::array& pixels) {
  if (pixels.dtype().kind() != 'u' || pixels.itemsize() != 1 ||
      pixels.ndim() != 3 || pixels.shape(2) != 3)
    throw py::value_error("a picture must be an (h, w, 3) uint8 array");
  const auto rgb =
      py::array_t<std::uint8_t,
                  py::array::c_style | py::array::forcecast>::ensure(pixels);
  RgbImage image;
  image.height = static_cast<int>(rgb.shape(0));
  image.width = static_cast<int>(rgb.shape(1));
  image.pixels.assign(rgb.data(), rgb.data() + rgb.size());
  WriteFileAtomically(path, EncodePng(image));
}

// The viewer page (web/viewer_page.h) of V and, when given, V2 with the
// targets, marks and report, written atomically to `path`.
void PyWriteHtml(const std::string& path, const py::array& vertices,
                 const py::array& faces, const py::object& result,
                 const py::object& report, const py::object& k1,
                 const py::object& k2, double scale, const py::object& radius,
                 const py::object& fixed, const py::object& region,
                 const std::string& title, const py::kwargs& option_values) {
  const Mesh mesh = MeshOf(vertices, faces);
  const ReconstructionOptions options =
      OptionsFromJson(OptionsJson(option_values));
  nlohmann::ordered_json report_json = nlohmann::ordered_json::object();
  if (!report.is_none()) {
    const std::string text =
        py::module_::import("json").attr("dumps")(report).cast<std::string>();
    report_json = nlohmann::ordered_json::parse(text, nullptr, false);
    if (report_json.is_discarded() || !report_json.is_object())
      throw py::value_error(
          "report must be a dict of JSON values, as reconstruct returns");
  }
  auto flags = [&mesh](const py::object& given, const char* name) {
    return given.is_none() ? std::vector<bool>()
                           : PerVertexFlags(AsArray(given, name),
                                            mesh.num_vertices(), name);
  };
  ViewerPage page;
  if (result.is_none()) {
    page = InputViewerPage(title, mesh, options);
    page.report = report_json;
  } else {
    const Mesh after = MeshOf(AsArray(result, "V2"), faces);
    std::optional<TargetField> targets;
    if (k1.is_none() != k2.is_none())
      throw py::value_error("give both k1 and k2, or neither");
    if (!k1.is_none())
      targets = TargetsOf(mesh, k1, k2, RadiusOf(mesh, scale, radius));
    page = EditViewerPage(
        title, mesh, after, targets ? &*targets : nullptr,
        flags(fixed, "fixed"), flags(region, "region"),
        report_json.value("flagged_vertices", std::vector<int>()), options,
        report_json);
  }
  WriteFileAtomically(path, ViewerHtml(page));
}

void RegisterErrors(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const MeshParseError& e) {  // the bytes, not the file access
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const InvalidInputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InsufficientMemoryError& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  (void)m;
}

}  // namespace
}  // namespace cdsp::python

namespace cdsp::python {
namespace {

// read_mesh, write_mesh.
void DefineMeshFiles(py::module_& m) {
  m.def(
      "remesh",
      [](const py::array& vertices, const py::array& faces,
         double edge_length, int iterations) {
        RemeshOptions options;
        options.edge_length = edge_length;
        options.iterations = iterations;
        const Mesh input = MeshOf(vertices, faces);
        Mesh remeshed;
        {
          py::gil_scoped_release release;
          remeshed = RemeshIsotropic(input, options);
        }
        return MeshArrays(remeshed);
      },
      py::arg("V"), py::arg("F"), py::arg("edge_length") = 0.0,
      py::arg("iterations") = 5,
      "A well-shaped copy of the surface (CGAL's isotropic remeshing at "
      "edge_length, 0: the mean edge length; borders kept, holes shorter "
      "around than three edge lengths closed): what to edit and solve "
      "where the input's slivers stall the solve (a report's "
      "stalled_by_triangles). Returns (V, F), new vertices and faces.");
  m.def(
      "read_mesh",
      [](const std::string& path) { return MeshArrays(ReadMesh(path)); },
      py::arg("path"),
      "Reads an OBJ, OFF, PLY or STL file and validates it. Returns (V, F): "
      "V an (n, 3) float64 array, F an (m, 3) int32 array. OSError for a "
      "file problem, ValueError for an invalid mesh.");
  m.def(
      "write_mesh",
      [](const std::string& path, const py::array& vertices,
         const py::array& faces, bool binary) {
        WriteOptions options;
        options.binary = binary;
        WriteMesh(path, MeshOf(vertices, faces), options);
      },
      py::arg("path"), py::arg("V"), py::arg("F"), py::arg("binary") = false,
      "Writes the mesh (format by extension), atomically.");
}

// Curvatures, principal_curvatures, edit, edit_table.
void DefineCurvatures(py::module_& m) {
  py::class_<Curvatures>(m, "Curvatures",
                         "Principal curvatures per vertex, k1 >= k2.")
      .def_property_readonly(
          "k1", [](const Curvatures& c) { return Array(c.field.k1); })
      .def_property_readonly(
          "k2", [](const Curvatures& c) { return Array(c.field.k2); })
      .def_property_readonly(
          "d1", [](const Curvatures& c) { return Array(c.field.d1); })
      .def_property_readonly(
          "d2", [](const Curvatures& c) { return Array(c.field.d2); })
      .def_property_readonly(
          "normal", [](const Curvatures& c) { return Array(c.field.normal); })
      .def_property_readonly(
          "area", [](const Curvatures& c) { return Array(c.field.area); })
      .def_readonly("radius", &Curvatures::radius,
                    "The region radius they were measured at.");
  m.def("principal_curvatures", &PyPrincipalCurvatures, py::arg("V"),
        py::arg("F"), py::arg("scale") = 0.0, py::arg("radius") = py::none(),
        py::arg("rule") = "tangent_plane", py::arg("reach") = "euclidean",
        "Principal curvatures over barycentric regions of radius `radius`, "
        "or `scale` times the mesh's average one-ring radius (0: the "
        "smallest scale), reaching that far in space ('euclidean') or along "
        "the surface ('geodesic'); edits of these curvatures build their "
        "coarse regions and neighbourhoods the same way (pass the same "
        "region_reach to reconstruct).");
  m.def("targets_from_spec", &PyTargetsFromSpec, py::arg("V"), py::arg("F"),
        py::arg("spec"), py::arg("rule") = "tangent_plane",
        py::arg("reach") = "euclidean", py::arg("source") = "spec",
        "The targets of an edit spec (the JSON text cdsp_edit --spec reads: "
        "docs/solver.md) as a list of (k1, k2, radius), one per scale, NaN "
        "where a vertex has no target: pass the first as reconstruct's k1, "
        "k2 and radius and the others as more_scales. Errors name `source`, "
        "the entry and the key.");
  m.def("edit", &PyEdit, py::arg("curvatures"), py::arg("name"),
        py::arg("which") = "both", py::arg("region") = py::none(),
        "An edit of the library's table by name, with its parameters as "
        "keywords (see edit_table()). Returns the targets (k1, k2).");
  m.def(
      "edit_table",
      [] {
        py::list edits;
        for (const EditDefinition& e : EditDefinitions()) {
          py::dict parameters;
          for (const std::string& p : e.parameters)
            parameters[py::str(p)] = FindEditParameter(p)->default_value;
          edits.append(py::dict(py::arg("name") = e.name,
                                py::arg("summary") = e.summary,
                                py::arg("parameters") = parameters));
        }
        return edits;
      },
      "The edits: name, what each does, its parameters and their defaults.");
}

// The shape sanity of V2 against V (same faces F), as reports give it.
py::dict PyShapeSanity(const py::array& vertices, const py::array& result,
                       const py::array& faces) {
  const Mesh input = MeshOf(vertices, faces);
  const Mesh after = MeshOf(result, faces);
  if (after.num_vertices() != input.num_vertices())
    throw InvalidInputError(
        "shape_sanity: V2 has " + std::to_string(after.num_vertices()) +
        " vertices, V has " + std::to_string(input.num_vertices()));
  const ShapeSanity s = MeasureShapeSanity(input, after, BuildTopology(input));
  py::dict d;
  d["max_stretch_contrast"] = s.max_stretch_contrast;
  d["stretched_edges"] = s.stretched_edges;
  d["max_displacement_roughness"] = s.max_roughness;
  d["rough_vertices"] = s.rough_vertices;
  d["worst_roughness_vertex"] = s.worst_vertex;
  d["new_creases"] = s.new_creases;
  d["new_crease_share"] = s.new_crease_share;
  d["max_bend_growth_degrees"] = s.max_bend_growth_degrees;
  d["flagged_vertices"] = s.flagged_vertices;
  const ShapeChange change = MeasureShapeChange(input, after.positions.data());
  d["max_shape_change_relative"] = change.max_relative;
  d["similarity_scale"] = change.scale;
  d["vertex_contrast"] =
      py::array_t<double>(static_cast<py::ssize_t>(s.vertex_contrast.size()),
                          s.vertex_contrast.data());
  d["vertex_roughness"] =
      py::array_t<double>(static_cast<py::ssize_t>(s.vertex_roughness.size()),
                          s.vertex_roughness.data());
  return d;
}

// The vertices a VertexSelection picks, as a bool array.
py::array_t<bool> PySelectVertices(const py::array& vertices,
                                   const py::array& faces,
                                   const py::object& below,
                                   double lowest_percent, bool boundary,
                                   const py::object& ids) {
  const Mesh mesh = MeshOf(vertices, faces);
  VertexSelection selection;
  if (!below.is_none())
    ParseBelow(below.cast<std::string>(), "below", selection);
  selection.lowest_percent = lowest_percent;
  selection.boundary = boundary;
  if (!ids.is_none()) selection.vertices = ids.cast<std::vector<int>>();
  const std::vector<bool> selected =
      SelectVertices(mesh, BuildTopology(mesh), selection);
  py::array_t<bool> array(static_cast<py::ssize_t>(selected.size()));
  std::copy(selected.begin(), selected.end(), array.mutable_data());
  return array;
}

// reconstruct, default_options, options.
void DefineReconstruction(py::module_& m) {
  m.def("select_vertices", &PySelectVertices, py::arg("V"), py::arg("F"),
        py::arg("below") = py::none(), py::arg("lowest_percent") = 0.0,
        py::arg("boundary") = false, py::arg("vertices") = py::none(),
        "The vertices the programs fix, as a bool array: below a plane "
        "('AXIS:VALUE', as cdsp_edit --fix_below), the lowest percent along "
        "y (at or below that percentile, as --fix_lowest), the boundary, and "
        "listed ids; the parts add up.");
  m.def("reconstruct", &PyReconstruct, py::arg("V"), py::arg("F"),
        py::arg("k1") = py::none(), py::arg("k2") = py::none(),
        py::arg("fixed") = py::none(), py::arg("scale") = 0.0,
        py::arg("radius") = py::none(), py::arg("more_scales") = py::none(),
        py::arg("progress") = py::none(),
        "The surface whose curvatures best match the targets k1, k2 (NaN: "
        "no target) at `scale` or `radius`, and those of `more_scales`, a "
        "list of (k1, k2, radius), with the `fixed` vertices held (their "
        "targets are their own curvatures unless fixed_targets='edited'). "
        "Solver options as keywords, named as in the report's options and "
        "options() (metric_weight=1000, max_outer_iterations=60, ...). "
        "Returns (V2, report). The GIL is released while solving; Ctrl-C "
        "stops at the next iteration.");
  m.def("shape_sanity", &PyShapeSanity, py::arg("V"), py::arg("V2"),
        py::arg("F"),
        "The shape sanity of V2 against V (same faces F), as reports give "
        "it: the largest stretch contrast and displacement roughness, the "
        "counts above 3 and 5, the flagged vertices, the shape change past "
        "the best similarity and its scale, and both measures per vertex "
        "(docs/solver.md, \"Spikes\").");
  m.def(
      "default_options",
      [] {
        return py::module_::import("json").attr("loads")(
            OptionsToJson(ReconstructionOptions()).dump());
      },
      "The solver's options and their defaults, as reconstruct takes them.");
  m.def(
      "options",
      [] {
        const nlohmann::ordered_json defaults =
            OptionsToJson(ReconstructionOptions());
        const py::object loads = py::module_::import("json").attr("loads");
        py::list rows;
        for (const OptionDefinition& o : OptionDefinitions())
          rows.append(py::dict(
              py::arg("name") = o.name,
              py::arg("default") = loads(defaults[o.name].dump()),
              py::arg("accepts") = o.accepted, py::arg("help") = o.help));
        return rows;
      },
      "The option table: each option's name (the keyword of reconstruct), "
      "default, the values it accepts and what it does.");
}

// render, write_png.
void DefinePictures(py::module_& m) {
  m.def("render", &PyRender, py::arg("V"), py::arg("F"),
        py::arg("field") = py::none(), py::arg("half_range") = 0.0,
        py::arg("width") = 480, py::arg("height") = 480,
        py::arg("azimuth") = 0.0, py::arg("elevation") = 0.0,
        "A shaded off-screen picture of the mesh, (height, width, 3) uint8: "
        "gray, or a per-vertex field on a blue-white-red scale over "
        "±half_range (0: the 95th percentile of |field|).");
  m.def("write_png", &PyWritePng, py::arg("path"), py::arg("picture"),
        "Writes an (h, w, 3) uint8 picture as PNG, atomically.");
  m.def("write_html", &PyWriteHtml, py::arg("path"), py::arg("V"), py::arg("F"),
        py::arg("V2") = py::none(), py::arg("report") = py::none(),
        py::arg("k1") = py::none(), py::arg("k2") = py::none(),
        py::arg("scale") = 0.0, py::arg("radius") = py::none(),
        py::arg("fixed") = py::none(), py::arg("region") = py::none(),
        py::arg("title") = "cdsp",
        "Writes the viewer page: one HTML file that opens in a browser from "
        "disk, with V (and the result V2, same faces F) to turn and compare, "
        "colored by κ1, κ2, H, K and, with the targets k1, k2 (as "
        "reconstruct takes them), the target H and |target - achieved|; the "
        "fixed and region vertices (bool arrays) and the report's flagged "
        "vertices marked, σ per outer iteration and the report's figures. "
        "principal_rule and region_reach as keywords, as reconstruct takes "
        "them (docs/studio.md).");
}

}  // namespace
}  // namespace cdsp::python

PYBIND11_MODULE(cdsp, m) {
  m.doc() =
      "Curvature-domain shape processing: principal curvatures of triangle "
      "meshes, their edits, and the surface that best matches edited "
      "curvatures.";
  cdsp::python::RegisterErrors(m);
  cdsp::python::DefineMeshFiles(m);
  cdsp::python::DefineCurvatures(m);
  cdsp::python::DefineReconstruction(m);
  cdsp::python::DefinePictures(m);
}
