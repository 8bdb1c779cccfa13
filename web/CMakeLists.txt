# Pages for the browser: the self-contained viewer of a result and the
# studio's page, with three.js (Debian's libjs-three) and the page's own
# scripts built into the library as text.
cdsp_add_module(web
  INTERNAL_HEADERS web_assets.h
  DEPENDS cdsp::solver cdsp::render cdsp::cgal nlohmann_json::nlohmann_json)

set(CDSP_THREE_JS_DIR /usr/share/javascript/three CACHE PATH
  "Folder of three.js (three.min.js, examples/js/controls/OrbitControls.js)")
foreach(file three.min.js examples/js/controls/OrbitControls.js)
  if(NOT EXISTS ${CDSP_THREE_JS_DIR}/${file})
    message(FATAL_ERROR "cdsp needs three.js (Debian package libjs-three): "
      "${CDSP_THREE_JS_DIR}/${file} was not found. Run scripts/setup.sh, or "
      "install libjs-three.")
  endif()
endforeach()

set(assets
  kThreeJs=${CDSP_THREE_JS_DIR}/three.min.js
  kOrbitControlsJs=${CDSP_THREE_JS_DIR}/examples/js/controls/OrbitControls.js
  kViewerJs=${CMAKE_CURRENT_SOURCE_DIR}/assets/viewer.js
  kViewerCss=${CMAKE_CURRENT_SOURCE_DIR}/assets/viewer.css
  kStudioJs=${CMAKE_CURRENT_SOURCE_DIR}/assets/studio.js)
set(asset_files)
foreach(entry IN LISTS assets)
  string(REGEX REPLACE "^[^=]*=" "" path "${entry}")
  list(APPEND asset_files ${path})
endforeach()
set(generated ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc)
string(REPLACE ";" "\\;" assets_argument "${assets}")
add_custom_command(OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} -DNAMESPACE=cdsp::web_assets
          "-DINPUTS=${assets_argument}" -P ${PROJECT_SOURCE_DIR}/cmake/CdspEmbedText.cmake
  DEPENDS ${asset_files} ${PROJECT_SOURCE_DIR}/cmake/CdspEmbedText.cmake
  COMMENT "Embedding the web pages' scripts")
target_sources(cdsp_web_library PRIVATE ${generated})
