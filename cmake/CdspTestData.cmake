# Test and benchmark meshes: every one comes with the project or its set-up.
#
# CDSP_CGAL_MESH_DIR: the meshes of Debian's libcgal-demo (bunny00.off,
#   fandisk.off, cow.off, refined_elephant.off, ...), unpacked once from its
#   data archive into the build tree.
# CDSP_FIXTURE_MESH_DIR: the small meshes the project writes itself
#   (tests/meshes/, see its README).
# Shapes with exact answers are generated in code (procedural_shapes.h).
set(CDSP_FIXTURE_MESH_DIR "${PROJECT_SOURCE_DIR}/tests/meshes")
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
      "libcgal-demo): the tests, benchmarks and cdsp_reproduce runs that read "
      "its meshes will fail. scripts/setup.sh installs it and configures again.")
  endif()
endif()
