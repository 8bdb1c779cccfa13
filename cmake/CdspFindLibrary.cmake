# cdsp_find_imported_library(PACKAGE TARGET HEADER LIBRARY [PATH_SUFFIXES ...])
# The body of a plain find module: finds HEADER and LIBRARY, reports
# PACKAGE_FOUND, and defines the imported target TARGET.
macro(cdsp_find_imported_library package target header library)
  find_path(${package}_INCLUDE_DIR ${header} PATH_SUFFIXES ${ARGN})
  find_library(${package}_LIBRARY ${library})
  include(FindPackageHandleStandardArgs)
  find_package_handle_standard_args(${package}
    REQUIRED_VARS ${package}_LIBRARY ${package}_INCLUDE_DIR)
  if(${package}_FOUND AND NOT TARGET ${target})
    add_library(${target} UNKNOWN IMPORTED)
    set_target_properties(${target} PROPERTIES
      IMPORTED_LOCATION "${${package}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${${package}_INCLUDE_DIR}")
  endif()
  mark_as_advanced(${package}_INCLUDE_DIR ${package}_LIBRARY)
endmacro()
