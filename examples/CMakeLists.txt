# Which shared object serves a symbol (no dependencies, so that a test can
# link it without cdsp::blas).
add_library(cdsp_symbol_probe STATIC symbol_probe.cc symbol_probe.h)
target_include_directories(cdsp_symbol_probe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdsp_symbol_probe PUBLIC ${CMAKE_DL_LIBS} PRIVATE cdsp_warnings)

# Support shared by the programs: --version, command line, error reporting.
add_library(cdsp_program_support STATIC program_support.cc program_support.h)
target_include_directories(cdsp_program_support PUBLIC ${PROJECT_SOURCE_DIR})
# cdsp::blas first, so that its BLAS serves every symbol it defines.
target_link_libraries(cdsp_program_support
  PUBLIC cdsp::blas cdsp::curvature cdsp::io cdsp_symbol_probe gflags
  PRIVATE cdsp_warnings)
target_compile_definitions(cdsp_program_support
  PRIVATE CDSP_VERSION="${PROJECT_VERSION}")

# The reconstruction's flags, for the programs that solve.
add_library(cdsp_solver_flags STATIC solver_flags.cc solver_flags.h)
target_link_libraries(cdsp_solver_flags PUBLIC cdsp_program_support cdsp::solver PRIVATE cdsp_warnings)

# The edit table's parameters as flags, for the programs that edit.
add_library(cdsp_edit_flags STATIC edit_flags.cc edit_flags.h)
target_link_libraries(cdsp_edit_flags PUBLIC cdsp_program_support cdsp::curvature PRIVATE cdsp_warnings)


function(cdsp_add_program name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE cdsp_program_support cdsp_warnings)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

cdsp_add_program(cdsp_check)
cdsp_add_program(cdsp_curvature)
target_link_libraries(cdsp_curvature PRIVATE cdsp::render cdsp::solver)
cdsp_add_program(cdsp_edit)
target_link_libraries(cdsp_edit PRIVATE
  cdsp_solver_flags cdsp_edit_flags cdsp::render nlohmann_json::nlohmann_json)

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
  cdsp_edit_flags cdsp_solver_flags cdsp::openmesh cdsp::render nlohmann_json::nlohmann_json)
target_compile_definitions(cdsp_reproduce PRIVATE
  CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")
