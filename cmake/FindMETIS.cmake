# Finds METIS (graph partitioning; nested-dissection orderings) and defines
# the imported target METIS::METIS.
include(${CMAKE_CURRENT_LIST_DIR}/CdspFindLibrary.cmake)
cdsp_find_imported_library(METIS METIS::METIS metis.h metis)
