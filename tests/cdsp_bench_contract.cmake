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
if(NOT plot MATCHES "whole solve, seconds")
  message(FATAL_ERROR "the plot has no whole-solve series")
endif()
# The rows of earlier runs, plotted together without running anything.
execute_process(
  COMMAND "${CDSP_BENCH}" --plot_from=${json_file},${json_file} --plot=${WORK_DIR}/again.svg
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "icosphere_10242" OR NOT EXISTS "${WORK_DIR}/again.svg")
  message(FATAL_ERROR "--plot_from failed (${status}):\n${out}\n${err}")
endif()
execute_process(
  COMMAND "${CDSP_BENCH}" --plot_from=${WORK_DIR}/absent.json
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "absent.json: cannot open")
  message(FATAL_ERROR "an absent --plot_from file: ${status}, ${err}")
endif()
# One case's input and result meshes, written for a look.
execute_process(
  COMMAND "${CDSP_BENCH}" --case=icosphere_2562 --numeric=none --floor=false --max_outer_iterations=2
          --input_mesh=${WORK_DIR}/in.off --result_mesh=${WORK_DIR}/out.off
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK_DIR}/in.off" OR NOT EXISTS "${WORK_DIR}/out.off")
  message(FATAL_ERROR "--input_mesh/--result_mesh failed (${status}):\n${err}")
endif()
file(SHA256 "${WORK_DIR}/in.off" in_hash)
file(SHA256 "${WORK_DIR}/out.off" out_hash)
if(in_hash STREQUAL out_hash)
  message(FATAL_ERROR "the result mesh is the input")
endif()
execute_process(
  COMMAND "${CDSP_BENCH}" --case=icosphere_2562,icosphere_10242 --result_mesh=${WORK_DIR}/two.off
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "need one case")
  message(FATAL_ERROR "--result_mesh with two cases: ${status}, ${err}")
endif()
message(STATUS "cdsp_bench: σ ${sigma}, ${lm_iterations} LM iterations, floor ×${floor_ratio}, Jacobian ×${jacobian_speedup}")
