cdsp_add_module(solver
  SOURCES
    edit_spec.cc energy_terms.cc option_table.cc process_memory.cc reconstruction.cc reference_resets.cc report_json.cc
    shape_energy.cc
    vertex_ordering.cc
  HEADERS edit_spec.h energy_terms.h option_table.h reconstruction.h report_json.h shape_energy.h solver_errors.h
  INTERNAL_HEADERS process_memory.h reference_resets.h vertex_ordering.h
  DEPENDS cdsp::residuals cdsp::curvature CHOLMOD::CHOLMOD nlohmann_json::nlohmann_json)
