# What the command-line programs share (examples/, benchmarks/): --version,
# the command line, error reporting, and the option and edit tables as flags.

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
