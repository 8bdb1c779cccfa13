# Runs cdsp_reproduce --reduced (every experiment on a small mesh, four
# outer iterations of at most two accepted steps, 8 LM iterations each) and
# checks that each experiment ran, left no flipped, degenerate or sliver
# face, reported a factorization per LM iteration, and reached at least its
# bound below; that the denoising experiments bring the normals closer to
# the clean mesh's than the noise left them; and that every render exists,
# with a viewer page per experiment (--html) and the index linking them.
# The bounds sit about 0.1 under what the reduced run reaches, so a change
# that costs an experiment that much σ fails here; docs/reproduction.md has
# the full run's values. The multi-scale terrain edits move slowly, so they
# run thirty outer iterations (eight for the others) and reach 0.147 and
# 0.624; fig6_multi_scale's bound sits 0.06 under its value.
set(bounds
  fig2_k1_double 0.73  fig2_k1_constant 0.77  fig2_k2_zero 0.60
  fig2_both_constant 0.81  fig2_k2_negate 0.60  fig2_cross_scale 0.80
  fig4_conformal 0.74  fig4_isometric 0.49
  fig5_clamp 0.87  fig5_cross_scale 0.70  fig5_enhance 0.82
  fig6_enhance 0.60  fig6_multi_scale 0.09  fig6_multi_scale_detail 0.52
  fig6_single_scale 0.83
  fig7_one_sided_clamp 0.86
  fig8_bilateral_fandisk 0.78  fig8_bilateral_bunny 0.75)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# ONLY (comma-separated experiment names, optional) runs those alone.
set(only_flag "")
if(ONLY)
  set(only_flag "--only=${ONLY}")
endif()
execute_process(COMMAND "${PROGRAM}" --reduced --html "--out=${WORK_DIR}" ${only_flag} RESULT_VARIABLE result
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cdsp_reproduce --reduced failed (${result}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
file(READ "${WORK_DIR}/summary.json" summary)
string(JSON count LENGTH "${summary}" experiments)
list(LENGTH bounds pairs)
math(EXPR expected "${pairs} / 2")
if(ONLY)
  string(REPLACE "," ";" only_list "${ONLY}")
  list(LENGTH only_list expected)
endif()
if(NOT count EQUAL expected)
  message(FATAL_ERROR "${count} experiments ran, ${expected} expected")
endif()
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${summary}" experiments ${i} name)
  string(JSON sigma GET "${summary}" experiments ${i} sigma)
  string(JSON flipped GET "${summary}" experiments ${i} flipped_faces)
  string(JSON degenerate GET "${summary}" experiments ${i} degenerate_faces)
  string(JSON slivers GET "${summary}" experiments ${i} sliver_faces)
  string(JSON smallest GET "${summary}" experiments ${i} smallest_angle_degrees)
  string(JSON lm GET "${summary}" experiments ${i} lm_iterations)
  string(JSON factorizations GET "${summary}" experiments ${i} factorizations)
  list(FIND bounds ${name} at)
  if(at LESS 0)
    message(FATAL_ERROR "no bound for experiment ${name}")
  endif()
  math(EXPR at "${at} + 1")
  list(GET bounds ${at} bound)
  if(sigma LESS bound OR NOT flipped EQUAL 0 OR NOT degenerate EQUAL 0)
    message(FATAL_ERROR "${name}: sigma ${sigma} (bound ${bound}), ${flipped} flipped, ${degenerate} degenerate faces")
  endif()
  # No slivers: no corner below half its floor (5°, or half the input's own
  # angle where that is smaller).
  if(NOT slivers EQUAL 0)
    message(FATAL_ERROR "${name}: ${slivers} sliver faces (smallest angle ${smallest}°)")
  endif()
  # Levenberg–Marquardt factorizes once per iteration, rejected ones included.
  if(NOT factorizations EQUAL lm OR lm LESS 1)
    message(FATAL_ERROR "${name}: ${factorizations} factorizations reported for ${lm} LM iterations")
  endif()
  set(images before after original target achieved)
  string(JSON against ERROR_VARIABLE no_denoising GET "${summary}" experiments ${i} against_clean)
  if(NOT no_denoising)
    string(JSON noisy GET "${against}" noisy mean_normal_error_degrees)
    string(JSON filtered GET "${against}" bilateral mean_normal_error_degrees)
    if(NOT filtered LESS noisy)
      message(FATAL_ERROR "${name}: normal error ${filtered}° after the filter, ${noisy}° before")
    endif()
    list(APPEND images clean laplacian taubin)
  endif()
  foreach(image ${images})
    if(NOT EXISTS "${WORK_DIR}/${name}_${image}.png")
      message(FATAL_ERROR "${name}: no ${image} render")
    endif()
  endforeach()
  file(READ "${WORK_DIR}/${name}.html" page LIMIT 200000)
  if(NOT page MATCHES "id=\"cdsp-data\">{\"title\":\"${name} ")
    message(FATAL_ERROR "${name}: no viewer page with its data")
  endif()
  file(READ "${WORK_DIR}/index.html" index)
  if(NOT index MATCHES "href=\"${name}.html\"")
    message(FATAL_ERROR "${name}: index.html does not link its page")
  endif()
  if(name STREQUAL "fig7_one_sided_clamp" AND NOT EXISTS "${WORK_DIR}/${name}_k2_histogram.svg")
    message(FATAL_ERROR "${name}: no κ2 histogram")
  endif()
endforeach()
