# Finds SuiteSparse's CHOLMOD (sparse Cholesky) and defines the imported
# target CHOLMOD::CHOLMOD.
include(${CMAKE_CURRENT_LIST_DIR}/CdspFindLibrary.cmake)
cdsp_find_imported_library(CHOLMOD CHOLMOD::CHOLMOD cholmod.h cholmod suitesparse)
