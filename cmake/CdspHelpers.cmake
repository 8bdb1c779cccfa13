# Helpers shared by the module folders.

# Warnings for cdsp's own code (dependencies' headers are system headers).
add_library(cdsp_warnings INTERFACE)
target_compile_options(cdsp_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

# cdsp_add_module(NAME [INTERNAL_HEADERS ...] [DEPENDS ...])
# A static library libcdsp_NAME (target cdsp_NAME_library, alias
# cdsp::NAME; programs may carry the plain names) of every .cc in the
# module's folder, exported and installed with its headers (every .h there)
# under include/cdsp/NAME: a file belongs to the module of its folder, so a
# new one needs no change here. Its headers are included as
# "cdsp/NAME/header.h" both here and once installed: the build tree's
# include/cdsp/NAME is a link to the module's folder.
# INTERNAL_HEADERS are the module's own (its sources and the tests include
# them), not installed: a public header never includes one.
function(cdsp_add_module name)
  cmake_parse_arguments(ARG "" "" "INTERNAL_HEADERS;DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  foreach(internal IN LISTS ARG_INTERNAL_HEADERS)
    list(REMOVE_ITEM headers ${CMAKE_CURRENT_SOURCE_DIR}/${internal})
  endforeach()
  set(target cdsp_${name}_library)
  add_library(${target} ${sources} ${headers})
  add_library(cdsp::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME cdsp_${name})
  set(include_root ${PROJECT_BINARY_DIR}/include)
  file(MAKE_DIRECTORY ${include_root}/cdsp)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${include_root}/cdsp/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${include_root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS}
    PRIVATE $<BUILD_INTERFACE:cdsp_warnings>)
  install(TARGETS ${target} EXPORT cdspTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${headers}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cdsp/${name})
endfunction()

# GCC 12 flags OpenMesh's own PropertyT<Vec3d>::push_back (it appends a
# default-constructed vector) as maybe-uninitialized: a false positive
# inside its headers, reported in every file that instantiates them.
function(cdsp_openmesh_sources)
  set_source_files_properties(${ARGN} PROPERTIES
    COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
endfunction()
