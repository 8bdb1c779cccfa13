# Conversion to and from OpenMesh, and its Laplacian smoother as a baseline of
# the denoising comparison (the paper's Figure 8).
cdsp_add_module(openmesh
  DEPENDS cdsp::core OpenMeshCore PRIVATE OpenMeshTools)
# OpenMesh's headers use M_PI and friends.
target_compile_definitions(cdsp_openmesh_library PUBLIC _USE_MATH_DEFINES)
cdsp_openmesh_sources(openmesh_conversion.cc openmesh_smoothing.cc)
