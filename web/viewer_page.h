#ifndef CDSP_WEB_VIEWER_PAGE_H_
#define CDSP_WEB_VIEWER_PAGE_H_

// The viewer page of a result: one HTML file that opens from disk in any
// browser with WebGL, with no server and no network. It holds three.js, the
// input and the result meshes (positions as base64 float32, faces as
// uint32), per-vertex fields, marked vertices and the report, and shows
// before and after side by side with one camera (or one of them), colored
// by a field with its color bar, σ per outer iteration, and the report's
// key figures. docs/studio.md describes the page.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/solver/reconstruction.h"

namespace cdsp {

/// A per-vertex quantity the meshes can be colored by.
struct ViewerField {
  std::string name;   ///< key, as the page's field menu and tests name it
  std::string label;  ///< shown, e.g. "κ1"
  std::string help;   ///< one line, shown beside the color bar
  /// One value per vertex on each side; empty: that side is shown shaded.
  std::vector<double> before, after;
  /// true: a diverging scale from −half_range to +half_range; false: values
  /// from 0 to half_range (a magnitude).
  bool signed_values = true;
  double half_range = 0;  ///< 0: FieldRange (render/) of both sides
};

/// Vertices the page marks with dots of one color (fixed, region, flagged).
struct ViewerMarks {
  std::string name;
  std::string label;
  std::string color;  ///< CSS hex, "#rrggbb"
  std::vector<int> vertices;
};

struct ViewerPage {
  std::string title;
  Mesh before;
  Mesh after;  ///< same faces as `before`; no vertices: only `before` shown
  std::vector<ViewerField> fields;
  std::vector<ViewerMarks> marks;
  /// The first view, as the renders turn (RenderOptions): about the
  /// vertical (y) axis, then about the horizontal (x) axis, in degrees.
  double azimuth_degrees = 0;
  double elevation_degrees = 0;
  /// The report as the program wrote it (ReportToJson and its own keys);
  /// the page shows its key figures and "sigma_per_outer_iteration".
  nlohmann::ordered_json report = nlohmann::ordered_json::object();
};

/// The page's data as its script reads it. Throws InvalidInputError when a
/// field or mark does not fit the meshes.
nlohmann::ordered_json ViewerData(const ViewerPage& page);

/// The whole page: scripts, styles and data in one HTML file.
std::string ViewerHtml(const ViewerPage& page);
/// The same from the page's data as ViewerData made it (made once when a
/// caller needs both).
std::string ViewerHtml(const std::string& title,
                       const nlohmann::ordered_json& data);

/// "elephant: scale, σ 0.995": how the pages and strips of an edit are
/// titled.
std::string EditTitle(const std::string& input, const std::string& op,
                      double sigma);

/// The studio's page (served by cdsp_studio; its data comes from the
/// server's API, docs/studio.md).
std::string StudioHtml();

/// One row of an index page: a page, its picture and its figures.
struct IndexEntry {
  std::string name;
  std::string description;
  std::string page;     ///< link to the entry's viewer page (relative)
  std::string picture;  ///< image shown for it (relative; "" for none)
  std::vector<std::pair<std::string, std::string>> figures;  ///< label, value
};

/// A plain HTML page listing `entries` (cdsp_reproduce --html's index).
std::string IndexHtml(const std::string& title,
                      const std::vector<IndexEntry>& entries);

/// The vertices set in `selection` (one flag per vertex), ascending.
std::vector<int> SelectedVertices(const std::vector<bool>& selection);

/// The page of one reconstruction of `input` into `result` (same faces):
/// κ1, κ2, H and K before and after, and with `targets` (null: none) the
/// target H (on the input) and |target − achieved| (on the result;
/// TargetErrors), all at the targets' scale (0 without) by `options`'
/// principal rule and region reach; the fixed vertices, the edit's
/// `region` and the shape sanity's `flagged` vertices marked (either
/// selection may be empty).
ViewerPage EditViewerPage(const std::string& title, const Mesh& input,
                          const Mesh& result, const TargetField* targets,
                          const std::vector<bool>& fixed,
                          const std::vector<bool>& region,
                          const std::vector<int>& flagged,
                          const ReconstructionOptions& options,
                          nlohmann::ordered_json report);

/// The input alone (no result yet), with its κ1, κ2, H and K at radius 0:
/// what the studio shows before a solve.
ViewerPage InputViewerPage(const std::string& title, const Mesh& input,
                           const ReconstructionOptions& options);

}  // namespace cdsp

#endif  // CDSP_WEB_VIEWER_PAGE_H_
