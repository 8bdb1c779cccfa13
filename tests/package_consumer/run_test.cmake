# Installs cdsp from CDSP_BUILD_DIR into a fresh prefix, then configures,
# builds and runs the consumer project against that prefix only, with the
# compiler and flags cdsp was built with (sanitizer builds need them).
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${CDSP_BUILD_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
    "-DEMBED_EXAMPLE=${EMBED_EXAMPLE}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer" "${TEST_MESH}")
if(NOT output STREQUAL "2904 5804 1 162\n")
  message(FATAL_ERROR "unexpected consumer output: '${output}'")
endif()
message(STATUS "consumer printed: ${output}")
run("${WORK_DIR}/build/reader" "${TEST_MESH}")
if(NOT output STREQUAL "2904 5804\n")
  message(FATAL_ERROR "unexpected reader output: '${output}'")
endif()
# The embedding example: cdsp's terms and one of its own in one problem.
run("${WORK_DIR}/build/embed_in_problem" "${EMBED_MESH}")
if(NOT output MATCHES "\nsigma 0\\.[5-9][0-9]*\n$")
  message(FATAL_ERROR "embed_in_problem reached no σ above 0.5: '${output}'")
endif()
message(STATUS "embed_in_problem printed: ${output}")
