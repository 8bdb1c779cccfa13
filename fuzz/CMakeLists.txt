# Fuzz targets. With CDSP_BUILD_FUZZERS (clang; the whole tree built with
# -fsanitize=fuzzer-no-link so the library's code guides the fuzzer) they
# are libFuzzer programs, which scripts/sanitize.sh builds and runs;
# otherwise, with the tests, each is built as a replay program that ctest
# runs over past findings (fuzz/regressions/), the robustness inputs and
# the generated seeds. docs/robustness.md says what each target checks.
set(cdsp_fuzz_targets fuzz_read_obj fuzz_read_off fuzz_read_ply fuzz_read_stl fuzz_curvature fuzz_solve
  fuzz_spec)

# Writes small seed meshes in every format and encoding.
add_executable(cdsp_fuzz_seeds fuzz_seeds.cc)
target_link_libraries(cdsp_fuzz_seeds PRIVATE cdsp::curvature cdsp::io cdsp_warnings)
target_include_directories(cdsp_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR})

foreach(target ${cdsp_fuzz_targets})
  if(target MATCHES "^fuzz_read_(.*)$")
    set(source read_mesh_fuzzer.cc)
    set(definitions CDSP_FUZZ_EXTENSION=".${CMAKE_MATCH_1}")
  else()
    string(REPLACE "fuzz_" "" kind ${target})
    set(source ${kind}_fuzzer.cc)
    set(definitions)
  endif()
  if(CDSP_BUILD_FUZZERS)
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target replay_${target})
    add_executable(${target} ${source} replay_main.cc)
  endif()
  target_compile_definitions(${target} PRIVATE ${definitions})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE cdsp::io cdsp::solver cdsp_warnings)
endforeach()

if(CDSP_BUILD_FUZZERS)
  configure_file(run_fuzzers.sh.in run_fuzzers.sh @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
elseif(CDSP_BUILD_TESTS)
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
  add_test(NAME fuzz_seeds COMMAND ${CMAKE_COMMAND} -E make_directory ${seeds})
  add_test(NAME fuzz_seeds_written COMMAND cdsp_fuzz_seeds ${seeds})
  set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seed_folder)
  set_tests_properties(fuzz_seeds_written PROPERTIES FIXTURES_REQUIRED fuzz_seed_folder FIXTURES_SETUP fuzz_seed_files)
  foreach(target ${cdsp_fuzz_targets})
    add_test(NAME ${target}_replay COMMAND replay_${target}
      ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/tests/robustness ${seeds})
    set_tests_properties(${target}_replay PROPERTIES FIXTURES_REQUIRED fuzz_seed_files
      ENVIRONMENT "${CDSP_TEST_ENVIRONMENT}")
  endforeach()
endif()
