# libFuzzer targets (clang; the whole tree built with
# -fsanitize=fuzzer-no-link so the library's code guides the fuzzer).
# scripts/sanitize.sh builds and runs them; fuzz/README.md says how.
foreach(format obj off ply stl)
  add_executable(fuzz_read_${format} read_mesh_fuzzer.cc)
  target_compile_definitions(fuzz_read_${format} PRIVATE CDSP_FUZZ_EXTENSION=".${format}")
  target_link_libraries(fuzz_read_${format} PRIVATE cdsp::io)
endforeach()
add_executable(fuzz_curvature curvature_fuzzer.cc)
target_link_libraries(fuzz_curvature PRIVATE cdsp::curvature cdsp::io)
add_executable(fuzz_solve solve_fuzzer.cc)
target_link_libraries(fuzz_solve PRIVATE cdsp::io cdsp::solver)
foreach(target fuzz_read_obj fuzz_read_off fuzz_read_ply fuzz_read_stl fuzz_curvature fuzz_solve)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE cdsp_warnings)
endforeach()

# Writes small seed meshes in every format and encoding (for the corpora).
add_executable(cdsp_fuzz_seeds fuzz_seeds.cc)
target_link_libraries(cdsp_fuzz_seeds PRIVATE cdsp::curvature cdsp::io cdsp_warnings)
target_include_directories(cdsp_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR})

configure_file(run_fuzzers.sh.in run_fuzzers.sh @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
