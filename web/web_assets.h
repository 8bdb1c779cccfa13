#ifndef CDSP_WEB_WEB_ASSETS_H_
#define CDSP_WEB_WEB_ASSETS_H_

// The pages' scripts and styles as text, built into the library from
// web/assets/ and Debian's three.js (web/CMakeLists.txt).

namespace cdsp::web_assets {

extern const char* const kThreeJs;          // three.min.js
extern const char* const kOrbitControlsJs;  // its OrbitControls
extern const char* const kViewerJs;         // assets/viewer.js
extern const char* const kViewerCss;        // assets/viewer.css
extern const char* const kStudioJs;         // assets/studio.js

}  // namespace cdsp::web_assets

#endif  // CDSP_WEB_WEB_ASSETS_H_
