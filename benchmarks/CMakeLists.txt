find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "CDSP_BUILD_BENCHMARKS needs Google Benchmark (Debian "
    "package libbenchmark-dev). Run scripts/setup.sh, or configure with "
    "-DCDSP_BUILD_BENCHMARKS=OFF.")
endif()

function(cdsp_add_benchmark name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE cdsp::cdsp benchmark::benchmark cdsp_warnings)
  target_compile_definitions(${name} PRIVATE
    CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")
endfunction()

cdsp_add_benchmark(mesh_io_benchmark)
cdsp_openmesh_sources(mesh_io_benchmark.cc)
cdsp_add_benchmark(curvature_benchmark)
add_executable(curvature_accuracy curvature_accuracy.cc)
target_link_libraries(curvature_accuracy PRIVATE cdsp::curvature cdsp::io cdsp_warnings)
target_compile_definitions(curvature_accuracy PRIVATE CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")
cdsp_add_benchmark(residuals_benchmark)

# The reconstruction harness (a gflags program sharing cdsp_edit's solver
# flags; see docs/benchmarks.md).
if(TARGET cdsp_solver_flags)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(cdsp_bench cdsp_bench.cc)
  target_link_libraries(cdsp_bench PRIVATE
    cdsp_solver_flags cdsp::openmesh CHOLMOD::CHOLMOD glog::glog nlohmann_json::nlohmann_json cdsp_warnings)
  target_compile_definitions(cdsp_bench PRIVATE
    CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")
  cdsp_openmesh_sources(cdsp_bench.cc)
  if(CDSP_BUILD_TESTS)
    # The fixed contract for scripts (fields, not speed) on two small cases.
    add_test(NAME cdsp_bench_contract COMMAND ${CMAKE_COMMAND}
      -DCDSP_BENCH=$<TARGET_FILE:cdsp_bench>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cdsp_bench_contract
      -P ${PROJECT_SOURCE_DIR}/tests/cdsp_bench_contract.cmake)
  endif()
endif()
