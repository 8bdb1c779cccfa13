# Conversion to and from OpenMesh, and its smoothers as the baselines of the
# denoising comparison (the paper's Figure 8).
cdsp_add_module(openmesh
  SOURCES denoising_comparison.cc openmesh_conversion.cc
  HEADERS denoising_comparison.h openmesh_conversion.h
  DEPENDS cdsp::core OpenMeshCore PRIVATE OpenMeshTools)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(cdsp_openmesh_library PUBLIC _USE_MATH_DEFINES)
cdsp_openmesh_sources(denoising_comparison.cc openmesh_conversion.cc)
