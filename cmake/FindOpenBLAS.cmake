# Finds OpenBLAS through its own package file (Debian's libopenblas-dev) and
# defines the imported target OpenBLAS::OpenBLAS.
find_package(OpenBLAS CONFIG QUIET)
if(OpenBLAS_LIBRARIES AND NOT TARGET OpenBLAS::OpenBLAS)
  add_library(OpenBLAS::OpenBLAS UNKNOWN IMPORTED)
  set_target_properties(OpenBLAS::OpenBLAS PROPERTIES
    IMPORTED_LOCATION "${OpenBLAS_LIBRARIES}"
    INTERFACE_INCLUDE_DIRECTORIES "${OpenBLAS_INCLUDE_DIRS}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenBLAS REQUIRED_VARS OpenBLAS_LIBRARIES
  VERSION_VAR OpenBLAS_VERSION)
