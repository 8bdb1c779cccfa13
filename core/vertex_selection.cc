#include "cdsp/core/vertex_selection.h"

#include <cmath>
#include <cstdlib>

#include "cdsp/core/errors.h"
#include "cdsp/core/statistics.h"

namespace cdsp {

std::vector<bool> SelectBall(const Mesh& mesh, const Eigen::Vector3d& center,
                             double radius) {
  std::vector<bool> selection(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    selection[v] = (mesh.vertex(v) - center).norm() <= radius;
  return selection;
}

std::vector<bool> SelectVertices(int num_vertices,
                                 const std::vector<int>& ids) {
  std::vector<bool> selection(num_vertices, false);
  for (int id : ids) {
    if (id < 0 || id >= num_vertices) {
      throw InvalidInputError("vertex " + std::to_string(id) +
                              " does not exist (the mesh has " +
                              std::to_string(num_vertices) + " vertices)");
    }
    selection[id] = true;
  }
  return selection;
}

void ParseBelow(const std::string& text, const std::string& source,
                VertexSelection& selection) {
  const std::size_t colon = text.find(':');
  const std::string axis = text.substr(0, colon);
  char* end = nullptr;
  const char* number =
      colon == std::string::npos ? "" : text.c_str() + colon + 1;
  const double value = std::strtod(number, &end);
  const int c = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
  if (c < 0 || colon == std::string::npos || end == number || *end != '\0' ||
      !std::isfinite(value))
    throw InvalidInputError(
        source + " must be AXIS:VALUE with AXIS x, y or z, not '" + text + "'");
  selection.below_axis = c;
  selection.below = value;
}

std::vector<bool> SelectVertices(const Mesh& mesh, const MeshTopology& topology,
                                 const VertexSelection& selection) {
  const int n = mesh.num_vertices();
  const auto axis_ok = [](int axis) { return axis >= 0 && axis < 3; };
  if ((selection.below_axis != -1 && !axis_ok(selection.below_axis)) ||
      !axis_ok(selection.lowest_axis))
    throw InvalidInputError("vertex selection: the axis must be 0, 1 or 2");
  if (!(selection.lowest_percent >= 0 && selection.lowest_percent <= 100))
    throw InvalidInputError(
        "vertex selection: the lowest share must lie in [0, 100] %");
  std::vector<bool> selected(n, false);
  if (selection.below_axis >= 0)
    for (int v = 0; v < n; ++v)
      if (mesh.positions[3 * v + selection.below_axis] < selection.below)
        selected[v] = true;
  if (selection.lowest_percent > 0 && n > 0) {
    std::vector<double> heights;
    for (int v = 0; v < n; ++v)
      heights.push_back(mesh.positions[3 * v + selection.lowest_axis]);
    const double below = Percentile(heights, selection.lowest_percent);
    for (int v = 0; v < n; ++v)
      if (mesh.positions[3 * v + selection.lowest_axis] <= below)
        selected[v] = true;
  }
  if (selection.boundary)
    for (int v = 0; v < n; ++v)
      if (topology.boundary_vertex[v]) selected[v] = true;
  const std::vector<bool> listed = SelectVertices(n, selection.vertices);
  for (int v = 0; v < n; ++v) selected[v] = selected[v] || listed[v];
  return selected;
}

}  // namespace cdsp
