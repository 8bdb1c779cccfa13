cdsp_add_module(solver
  INTERNAL_HEADERS metric_evolution.h multilevel.h process_memory.h reference_resets.h
    result_measures.h solve_monitor.h solve_setup.h vertex_ordering.h
  DEPENDS cdsp::residuals cdsp::curvature cdsp::openmesh CHOLMOD::CHOLMOD nlohmann_json::nlohmann_json)
# The hierarchy of the solve on several levels decimates with OpenMesh.
cdsp_openmesh_sources(multilevel.cc reconstruction.cc)
