# Runs cdsp_bench on the two smallest cases with numeric Jacobians too and checks
# that its JSON holds every field scripts rely on, with sensible values.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(json_file "${WORK_DIR}/bench.json")
execute_process(
  COMMAND "${CDSP_BENCH}" --case=icosphere_2562,icosphere_10242 --numeric=all --max_outer_iterations=6
          --max_lm_iterations=1 --json=${json_file}
          --plot=${WORK_DIR}/plot.svg
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cdsp_bench failed (${status}):\n${out}\n${err}")
endif()
file(READ "${json_file}" text)
string(JSON count LENGTH "${text}")
if(NOT count EQUAL 2)
  message(FATAL_ERROR "expected two case objects, got ${count}:\n${text}")
endif()
foreach(key case vertices lm_iterations total_seconds floor_ratio jacobian_speedup sigma peak_rss_mb
            unknowns jacobian_nonzeros factorization_seconds lm_iteration_seconds
            input_smallest_angle_degrees)
  string(JSON value ERROR_VARIABLE missing GET "${text}" 0 ${key})
  if(missing)
    message(FATAL_ERROR "no '${key}' in the case object:\n${text}")
  endif()
  set(${key} "${value}")
endforeach()
if(NOT case STREQUAL "icosphere_2562" OR NOT vertices EQUAL 2562)
  message(FATAL_ERROR "wrong case: ${case}, ${vertices} vertices")
endif()
# κ → 0.8 κ on a sphere is met exactly by a larger sphere.
if(sigma LESS 0.99 OR lm_iterations LESS 1)
  message(FATAL_ERROR "σ ${sigma} after ${lm_iterations} iterations")
endif()
if(NOT floor_ratio GREATER 0 OR NOT jacobian_speedup GREATER 1 OR NOT peak_rss_mb GREATER 0)
  message(FATAL_ERROR "floor ratio ${floor_ratio}, Jacobian speed-up ${jacobian_speedup}, RSS ${peak_rss_mb}")
endif()
# A subdivided icosahedron's smallest corners are about 54°, in degrees.
if(input_smallest_angle_degrees LESS 40 OR input_smallest_angle_degrees GREATER 60)
  message(FATAL_ERROR "the input's smallest angle: ${input_smallest_angle_degrees}")
endif()
file(READ "${WORK_DIR}/plot.svg" plot)
if(NOT plot MATCHES "exponent")
  message(FATAL_ERROR "the plot has no fitted exponents")
endif()
message(STATUS "cdsp_bench: σ ${sigma}, ${lm_iterations} LM iterations, floor ×${floor_ratio}, Jacobian ×${jacobian_speedup}")
