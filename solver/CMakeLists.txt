cdsp_add_module(solver
  INTERNAL_HEADERS process_memory.h reference_resets.h vertex_ordering.h
  DEPENDS cdsp::residuals cdsp::curvature CHOLMOD::CHOLMOD nlohmann_json::nlohmann_json)
