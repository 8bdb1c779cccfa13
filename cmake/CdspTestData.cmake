# Test and benchmark meshes.
#
# CDSP_SHARED_MESH_DIR: the meshes that sit beside the repository in
#   ../shared/data/meshes (read in place, never copied).
# CDSP_CGAL_MESH_DIR: the meshes of Debian's libcgal-demo (bunny00.off,
#   fandisk.off, armadillo.off, ...), unpacked once from its data archive
#   into the build tree.
set(CDSP_SHARED_MESH_DIR "${PROJECT_SOURCE_DIR}/../shared/data/meshes"
  CACHE PATH "Folder of the shared test meshes")
set(CDSP_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
  CACHE FILEPATH "libcgal-demo's data archive")
set(CDSP_CGAL_MESH_DIR "${PROJECT_BINARY_DIR}/data/cgal/meshes")

if(NOT EXISTS "${CDSP_CGAL_MESH_DIR}/bunny00.off")
  if(EXISTS "${CDSP_CGAL_DATA_ARCHIVE}")
    set(staging "${PROJECT_BINARY_DIR}/data/cgal-unpacking")
    file(REMOVE_RECURSE "${staging}")
    file(ARCHIVE_EXTRACT INPUT "${CDSP_CGAL_DATA_ARCHIVE}"
      DESTINATION "${staging}" PATTERNS "data/meshes/*")
    file(REMOVE_RECURSE "${CDSP_CGAL_MESH_DIR}")
    file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/data/cgal")
    file(RENAME "${staging}/data/meshes" "${CDSP_CGAL_MESH_DIR}")
    file(REMOVE_RECURSE "${staging}")
  else()
    message(WARNING "${CDSP_CGAL_DATA_ARCHIVE} is missing (Debian package "
      "libcgal-demo): the tests and benchmarks that read its meshes will fail. "
      "Run scripts/setup.sh.")
  endif()
endif()
if(NOT EXISTS "${CDSP_SHARED_MESH_DIR}/bunny_3k.off")
  message(WARNING "No shared meshes in ${CDSP_SHARED_MESH_DIR}: the tests "
    "that read them will fail. Set CDSP_SHARED_MESH_DIR.")
endif()
