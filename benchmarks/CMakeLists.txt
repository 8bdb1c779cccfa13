find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "CDSP_BUILD_BENCHMARKS needs Google Benchmark (Debian "
    "package libbenchmark-dev). Run scripts/setup.sh, or configure with "
    "-DCDSP_BUILD_BENCHMARKS=OFF.")
endif()

add_executable(mesh_io_benchmark mesh_io_benchmark.cc)
cdsp_openmesh_sources(mesh_io_benchmark.cc)
target_link_libraries(mesh_io_benchmark PRIVATE
  cdsp::cdsp benchmark::benchmark cdsp_warnings)
target_compile_definitions(mesh_io_benchmark PRIVATE
  CDSP_SHARED_MESH_DIR="${CDSP_SHARED_MESH_DIR}"
  CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")
