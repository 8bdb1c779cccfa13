function(cdsp_add_program name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE cdsp_program_support cdsp_warnings)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

cdsp_add_program(cdsp_check)
cdsp_add_program(cdsp_curvature)
target_link_libraries(cdsp_curvature PRIVATE cdsp::render)
cdsp_add_program(cdsp_edit)
target_link_libraries(cdsp_edit PRIVATE
  cdsp_solver_flags cdsp_edit_flags cdsp::cgal cdsp::render cdsp::web nlohmann_json::nlohmann_json)

# cdsp's energy in a Ceres problem of the program's own (the embedding API,
# solver/shape_energy.h); the package test builds it against the installed
# package too.
add_executable(embed_in_problem embed_in_problem.cc)
target_include_directories(embed_in_problem PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(embed_in_problem PRIVATE cdsp::blas cdsp::io cdsp::solver cdsp_warnings)

# The paper's experiments (docs/reproduction.md).
cdsp_add_program(cdsp_reproduce)
cdsp_openmesh_sources(cdsp_reproduce.cc)
target_link_libraries(cdsp_reproduce PRIVATE
  cdsp_edit_flags cdsp_solver_flags cdsp::openmesh cdsp::render cdsp::web nlohmann_json::nlohmann_json)
target_compile_definitions(cdsp_reproduce PRIVATE
  CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")

# The studio: a local web server (cpp-httplib, built with the compile
# definitions of Debian's shared library) around web/studio.h.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CDSP_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
endif()
if(NOT CDSP_HTTPLIB_FOUND)
  message(FATAL_ERROR "cdsp_studio needs cpp-httplib (Debian package "
    "libcpp-httplib-dev), which was not found. Run scripts/setup.sh, or "
    "install libcpp-httplib-dev.")
endif()
cdsp_add_program(cdsp_studio)
target_link_libraries(cdsp_studio PRIVATE
  cdsp_solver_flags cdsp::io cdsp::web PkgConfig::CDSP_HTTPLIB Threads::Threads)
