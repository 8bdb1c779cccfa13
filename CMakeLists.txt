cmake_minimum_required(VERSION 3.16)
project(cdsp VERSION 0.1.0 DESCRIPTION "Curvature-domain shape processing" LANGUAGES CXX)

option(CDSP_BUILD_TESTS "Build the GoogleTest suites (run with ctest)" ON)
option(CDSP_BUILD_EXAMPLES "Build the command-line programs" ON)
option(CDSP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CDSP_BUILD_PYTHON "Build the Python module (pybind11, numpy)" ON)
option(CDSP_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/sanitize.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CdspDependencies)
include(CdspHelpers)
include(CdspTestData)

# Modules, each depending only on those above it (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(curvature)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(openmesh)
add_subdirectory(cgal)
add_subdirectory(residuals)
add_subdirectory(solver)
add_subdirectory(web)

# Umbrella target: everything the library offers.
add_library(cdsp INTERFACE)
add_library(cdsp::cdsp ALIAS cdsp)
target_link_libraries(cdsp INTERFACE
  cdsp::core cdsp::curvature cdsp::io cdsp::render cdsp::openmesh cdsp::cgal cdsp::residuals cdsp::solver cdsp::web)
install(TARGETS cdsp EXPORT cdspTargets)

if(CDSP_BUILD_EXAMPLES OR CDSP_BUILD_BENCHMARKS)
  add_subdirectory(cli)
endif()
if(CDSP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CDSP_BUILD_TESTS)
  enable_testing()
  # Sanitizer builds read the suppressions; other builds ignore the variable.
  set(CDSP_TEST_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan_suppressions.txt:print_suppressions=0")
  add_subdirectory(tests)
endif()
if(CDSP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(CDSP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CDSP_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CDSP_BUILD_FUZZERS needs clang (libFuzzer); scripts/sanitize.sh configures it.")
endif()
if(CDSP_BUILD_FUZZERS OR CDSP_BUILD_TESTS)
  add_subdirectory(fuzz)  # libFuzzer programs, or their replays as tests
endif()

include(CdspPackage)
