find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "CDSP_BUILD_TESTS needs GoogleTest (Debian packages "
    "libgtest-dev libgmock-dev). Run scripts/setup.sh, or configure with "
    "-DCDSP_BUILD_TESTS=OFF.")
endif()
include(GoogleTest)

add_library(cdsp_test_support STATIC test_support.cc test_support.h)
target_include_directories(cdsp_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdsp_test_support PUBLIC GTest::gtest Ceres::ceres PRIVATE cdsp_warnings)
target_compile_definitions(cdsp_test_support PRIVATE
  CDSP_FIXTURE_MESH_DIR="${CDSP_FIXTURE_MESH_DIR}"
  CDSP_CGAL_MESH_DIR="${CDSP_CGAL_MESH_DIR}")

set(suites
  curvature_edits_test.cc
  curvature_plots_test.cc
  edit_figure_test.cc
  curvature_real_meshes_test.cc
  curvature_tensor_test.cc
  denoising_comparison_test.cc
  discrete_geometry_test.cc
  edge_incidence_test.cc
  edit_table_test.cc
  enum_names_test.cc
  mesh_geometry_test.cc
  isotropic_remeshing_test.cc
  mesh_io_test.cc
  mesh_statistics_test.cc
  mesh_validation_test.cc
  procedural_shapes_test.cc
  real_meshes_test.cc
  reconstruction_test.cc
  report_json_test.cc
  remesh_choice_test.cc
  option_table_test.cc
  vertex_ordering_test.cc
  vertex_selection_test.cc
  residuals_test.cc
  shape_energy_test.cc
  mesh_topology_test.cc
  file_access_test.cc
  module_rules_test.cc
  multilevel_test.cc
  regions_test.cc
  statistics_test.cc
  score_test.cc
  shape_sanity_test.cc
  openmesh_conversion_test.cc
  mesh_render_test.cc
  format_test.cc
  text_scanner_test.cc
  disjoint_sets_test.cc
  reference_resets_test.cc
  web_test.cc)
if(CDSP_BUILD_EXAMPLES)
  list(APPEND suites programs_test.cc robustness_test.cc)
endif()
add_executable(cdsp_tests ${suites})
cdsp_openmesh_sources(real_meshes_test.cc mesh_statistics_test.cc curvature_real_meshes_test.cc
  denoising_comparison_test.cc openmesh_conversion_test.cc multilevel_test.cc)
target_link_libraries(cdsp_tests PRIVATE
  cdsp::cdsp cdsp_test_support GTest::gtest_main cdsp_warnings)
target_compile_definitions(cdsp_tests PRIVATE
  CDSP_CURVATURE_DOC="${PROJECT_SOURCE_DIR}/docs/curvature.md"
  CDSP_SOLVER_DOC="${PROJECT_SOURCE_DIR}/docs/solver.md"
  CDSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CDSP_BUILD_EXAMPLES)
  target_link_libraries(cdsp_tests PRIVATE cdsp_program_support)
  target_compile_definitions(cdsp_tests PRIVATE
    CDSP_CHECK="$<TARGET_FILE:cdsp_check>"
    CDSP_CURVATURE="$<TARGET_FILE:cdsp_curvature>"
    CDSP_EDIT="$<TARGET_FILE:cdsp_edit>"
    CDSP_REPRODUCE="$<TARGET_FILE:cdsp_reproduce>"
    CDSP_STUDIO="$<TARGET_FILE:cdsp_studio>"
    CDSP_VERSION="${PROJECT_VERSION}"
    CDSP_ROBUSTNESS_DOC="${PROJECT_SOURCE_DIR}/docs/robustness.md"
    CDSP_ROBUSTNESS_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/robustness")
  add_dependencies(cdsp_tests cdsp_check cdsp_curvature cdsp_edit cdsp_reproduce
    cdsp_studio)
endif()
gtest_discover_tests(cdsp_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
  PROPERTIES ENVIRONMENT "${CDSP_TEST_ENVIRONMENT}")

# Link order is what this one tests, so it is its own program.
if(TARGET cdsp_symbol_probe)
  add_executable(blas_link_test blas_link_test.cc)
  target_link_libraries(blas_link_test PRIVATE
    cdsp::blas Ceres::ceres cdsp_symbol_probe GTest::gtest_main cdsp_warnings)
  gtest_discover_tests(blas_link_test)
endif()

# The installed package, used from a project outside this tree.
add_test(NAME package_consumer COMMAND ${CMAKE_COMMAND}
  -DCDSP_BUILD_DIR=${PROJECT_BINARY_DIR}
  -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
  -DTEST_MESH=${CDSP_CGAL_MESH_DIR}/cow.off
  -DEMBED_MESH=${CDSP_CGAL_MESH_DIR}/sphere966.off
  -DEMBED_EXAMPLE=${PROJECT_SOURCE_DIR}/examples/embed_in_problem.cc
  "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
  "-DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run_test.cmake)


# The paper's experiments, reduced, each with a σ bound.
if(CDSP_BUILD_EXAMPLES)
  # Under AddressSanitizer one experiment of each kind (several scales and
  # regions have tests of their own): there each solve costs ten times as
  # much, and the release build runs them all.
  set(reproduce_only "")
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    set(reproduce_only "fig2_k2_negate,fig4_isometric,fig5_cross_scale,fig6_single_scale,fig8_bilateral_bunny")
  endif()
  add_test(NAME cdsp_reproduce_reduced COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:cdsp_reproduce> -DONLY=${reproduce_only}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cdsp_reproduce_reduced
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cdsp_reproduce_reduced.cmake)
  # The longest test: a high cost has ctest start it first.
  set_tests_properties(cdsp_reproduce_reduced PROPERTIES ENVIRONMENT "${CDSP_TEST_ENVIRONMENT}"
    COST 1000)
endif()

# A documentation page's first C++ block, compiled as the body of main (its
# #include lines on top) and run in the libcgal-demo mesh folder: the docs'
# examples cannot drift from the API.
function(cdsp_doc_snippet name doc)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${doc})
  file(READ ${doc} text)
  if(NOT text MATCHES "```cpp\n([^`]*)```")
    message(FATAL_ERROR "${doc} has no C++ block")
  endif()
  set(block "${CMAKE_MATCH_1}")
  string(REGEX MATCHALL "#include [^\n]*" includes "${block}")
  list(JOIN includes "\n" includes)
  string(REGEX REPLACE "#include [^\n]*\n" "" body "${block}")
  set(source ${CMAKE_CURRENT_BINARY_DIR}/doc_snippet_${name}.cc)
  file(WRITE ${source}.new "${includes}\n\nint main() {\n${body}  return 0;\n}\n")
  configure_file(${source}.new ${source} COPYONLY)
  add_executable(doc_snippet_${name} ${source})
  target_link_libraries(doc_snippet_${name} PRIVATE cdsp::cdsp cdsp_warnings)
  add_test(NAME doc_snippet_${name} COMMAND doc_snippet_${name}
    WORKING_DIRECTORY ${CDSP_CGAL_MESH_DIR})
endfunction()
cdsp_doc_snippet(curvature ${PROJECT_SOURCE_DIR}/docs/curvature.md)

# The viewer page and the studio in headless Chromium (tests/browser;
# scripts/setup.sh --tests installs chromium, chromium-driver and
# python3-selenium), with Debian's python3 and its numpy.
if(CDSP_BUILD_EXAMPLES)
  find_program(CDSP_TEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(CDSP_TEST_PYTHON python3)
  add_test(NAME browser_tests
    COMMAND ${CDSP_TEST_PYTHON} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/browser)
  set_tests_properties(browser_tests PROPERTIES COST 500 ENVIRONMENT
    "CDSP_EDIT=$<TARGET_FILE:cdsp_edit>;CDSP_STUDIO=$<TARGET_FILE:cdsp_studio>;CDSP_CGAL_MESH_DIR=${CDSP_CGAL_MESH_DIR};CDSP_SCREENSHOTS=${CMAKE_CURRENT_BINARY_DIR}/browser_screenshots;${CDSP_TEST_ENVIRONMENT}")
endif()
