#ifndef CDSP_RENDER_EDIT_FIGURE_H_
#define CDSP_RENDER_EDIT_FIGURE_H_

#include <string>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/io/file_access.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"

namespace cdsp {

/// One picture of a figure: a mesh shaded gray, or colored by a per-vertex
/// field on the diverging scale (DivergingColor).
struct FigurePanel {
  std::string name;   ///< the picture's part of a file name (STEM_name.png)
  std::string label;  ///< written above the picture in the strip
  const Mesh* mesh = nullptr;
  std::vector<double> field;  ///< one value per vertex; empty: gray
  /// Vertices drawn in kMarkColor over the gray or the field (the shape
  /// sanity's flagged vertices, core/shape_sanity.h).
  std::vector<int> marked;
};

/// The color of FigurePanel::marked vertices: a saturated green that the
/// gray shading and the blue-to-red diverging scale never take.
inline constexpr std::array<std::uint8_t, 3> kMarkColor = {0, 200, 60};

struct FigureOptions {
  /// The camera and the size of each full picture. With frame_radius 0 the
  /// frame holds every panel's mesh, so that all share one view.
  RenderOptions view;
  int panel_size = 320;  ///< side of each picture in the strip, in pixels
  /// The color scale runs from −half_range to +half_range; 0: FieldRange of
  /// the first colored panel's field.
  double field_half_range = 0;
  std::string field_label = "mean curvature H";
  std::string title;  ///< written above the strip (none when empty)
};

struct Figure {
  std::vector<RgbImage> pictures;  ///< one per panel, of the view's size
  /// Every panel in a row under its label, with the color scale (its range
  /// and field label) under the colored panels.
  RgbImage strip;
};

/// Renders the panels (RenderMesh, OSMesa). Throws InvalidInputError for a
/// panel without a mesh, a field of the wrong size or a size out of range,
/// and cdsp::Error when no OpenGL context can be made.
Figure RenderFigure(const std::vector<FigurePanel>& panels,
                    const FigureOptions& options);

/// The half range of a diverging plot of `values`: the 95th percentile of
/// their magnitudes, or 1 for a field that is zero (nearly) everywhere.
double FieldRange(const std::vector<double>& values);

/// The panels of an edit, as the paper's Figure 5 shows one: the input and
/// the result shaded ("before", "after"), then the mean curvature of the
/// input ("original"), the targets ("target", on the input) and the result
/// ("achieved"), on one color scale.
std::vector<FigurePanel> EditPanels(const Mesh& before, const Mesh& after,
                                    std::vector<double> original,
                                    std::vector<double> target,
                                    std::vector<double> achieved);

/// Marks `vertices` (the shape sanity's flagged vertices) on the result's
/// panels of EditPanels ("after", "achieved") and adds their count to the
/// labels; nothing when there are none.
void MarkResultVertices(const std::vector<int>& vertices,
                        std::vector<FigurePanel>& panels);

/// The mean curvature the targets ask for, H = (κ̂1 + κ̂2) / 2, and the
/// original's H where a vertex has no target.
std::vector<double> TargetMeanCurvatures(const TargetField& targets,
                                         const CurvatureField& original);

/// The figure as files, every name STEM + part: a PNG per panel
/// (STEM<name>.png), with `colored_meshes` a binary PLY per colored panel
/// (its mesh colored as in the picture, the field as vertex property "H"),
/// and STEMstrip.png.
std::vector<FileContent> FigureFiles(const std::vector<FigurePanel>& panels,
                                     const FigureOptions& options,
                                     const std::string& stem,
                                     bool colored_meshes);

}  // namespace cdsp

#endif  // CDSP_RENDER_EDIT_FIGURE_H_
