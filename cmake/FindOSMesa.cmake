# Finds Mesa's off-screen OpenGL (libosmesa6-dev) and defines the imported
# target OSMesa::OSMesa.
include(${CMAKE_CURRENT_LIST_DIR}/CdspFindLibrary.cmake)
cdsp_find_imported_library(OSMesa OSMesa::OSMesa GL/osmesa.h OSMesa)
