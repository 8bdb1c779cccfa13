#include "cdsp/solver/edit_spec.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/curvature/regions.h"

namespace cdsp {
namespace {

// {"center": [x, y, z], "radius": r} or {"vertices": [ids]}.
std::vector<bool> SpecRegion(const nlohmann::json& region, const Mesh& mesh,
                             const std::string& where) {
  if (!region.is_object())
    throw InvalidInputError(where + ": a region is an object");
  for (const auto& [key, value] : region.items()) {
    if (key != "center" && key != "radius" && key != "vertices")
      throw InvalidInputError(where + ": unknown key '" + key + "'");
  }
  if (region.contains("vertices")) {
    if (region.contains("center"))
      throw InvalidInputError(where + ": give center and radius, or vertices");
    try {
      return RequireSomeVertex(
          SelectVertices(mesh.num_vertices(),
                         region.at("vertices").get<std::vector<int>>()),
          where);
    } catch (const InvalidInputError& error) {
      throw InvalidInputError(where + ": " + error.what());
    }
  }
  const auto center = region.at("center").get<std::vector<double>>();
  const double radius = region.at("radius").get<double>();
  if (center.size() != 3 || !(radius > 0))
    throw InvalidInputError(where + ": center needs 3 numbers and radius > 0");
  return RequireSomeVertex(
      SelectBall(mesh, {center[0], center[1], center[2]}, radius), where);
}

// "op", "which", "region" and the edit's parameters (null for an absent
// clamp bound).
EditRequest SpecEdit(const nlohmann::json& item, const Mesh& mesh,
                     const std::string& where) {
  if (!item.is_object())
    throw InvalidInputError(where + ": an edit is an object");
  EditRequest e;
  for (const auto& [key, value] : item.items()) {
    const EditParameter* parameter = FindEditParameter(key);
    if (key == "op") {
      e.name = value.get<std::string>();
    } else if (key == "which") {
      e.which = ParseName<Which>(value.get<std::string>(), where + ".which");
    } else if (key == "region") {
      e.selection = SpecRegion(value, mesh, where + ".region");
    } else if (parameter == nullptr) {
      throw InvalidInputError(where + ": unknown key '" + key + "'");
    } else if (value.is_null() && parameter->kind == EditValueKind::kBound) {
      e.values[key] = parameter->default_value;
    } else if (!value.is_number()) {
      throw InvalidInputError(where + "." + key + " must be " +
                              EditValueKindText(parameter->kind) + ", not " +
                              value.dump());
    } else {
      e.values[key] = value.get<double>();
    }
  }
  return e;
}

// One entry of "scales": the field at its scale, then its edits in order.
TargetField SpecScale(const nlohmann::json& entry, const EditContext& c,
                      const std::string& where) {
  if (!entry.is_object())
    throw InvalidInputError(where + ": a scale is an object");
  for (const auto& [key, value] : entry.items())
    if (key != "scale" && key != "region" && key != "edits")
      throw InvalidInputError(where + ": unknown key '" + key + "'");
  const double scale = entry.value("scale", 0.0);
  if (!(scale >= 0))
    throw InvalidInputError(where + ": scale must not be negative");
  const CurvatureField field = ComputeCurvatureField(
      c.mesh, c.topology,
      BuildRegions(c.mesh, c.topology, scale * c.one_ring, c.reach), c.rule);
  std::vector<bool> region;
  if (entry.contains("region"))
    region = SpecRegion(entry.at("region"), c.mesh, where + ".region");
  TargetField t = TargetsFromField(field, region.empty() ? nullptr : &region);
  int k = 0;
  for (const nlohmann::json& item :
       entry.value("edits", nlohmann::json::array())) {
    const std::string edit_where =
        where + ".edits[" + std::to_string(k++) + "]";
    const EditRequest e = SpecEdit(item, c.mesh, edit_where);
    try {
      ApplyEdit(e, c, t);
    } catch (const InvalidInputError& error) {
      throw InvalidInputError(edit_where + ": " + error.what());
    }
  }
  return t;
}

}  // namespace

MultiScaleTargets TargetsFromSpec(std::string_view text,
                                  const EditContext& context,
                                  const std::string& source) {
  try {
    const nlohmann::json spec = nlohmann::json::parse(text);
    if (!spec.is_object())
      throw InvalidInputError(source + ": a spec is an object with \"scales\"");
    for (const auto& [key, value] : spec.items())
      if (key != "scales")
        throw InvalidInputError(source + ": unknown key '" + key + "'");
    if (!spec.at("scales").is_array())
      throw InvalidInputError(source + ": \"scales\" is a list");
    MultiScaleTargets targets;
    int s = 0;
    for (const nlohmann::json& entry : spec.at("scales"))
      targets.push_back(SpecScale(
          entry, context, source + ": scales[" + std::to_string(s++) + "]"));
    if (targets.empty()) throw InvalidInputError(source + ": no scales");
    return targets;
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInputError(source + ": " + e.what());
  }
}

}  // namespace cdsp
