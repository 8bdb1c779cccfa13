# Finds every dependency of cdsp. A missing one stops the configuration with
# the Debian package that provides it; scripts/setup.sh installs them all.

macro(cdsp_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "cdsp needs ${package} (Debian package ${debian_package}), which was "
      "not found. Run scripts/setup.sh, or install ${debian_package}.")
  endif()
endmacro()

find_package(Threads REQUIRED)
cdsp_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
cdsp_require(OpenMesh libopenmesh-dev)
cdsp_require(CGAL libcgal-dev)
cdsp_require(Ceres libceres-dev 2.1)
cdsp_require(glog libgoogle-glog-dev)
cdsp_require(gflags libgflags-dev)
cdsp_require(OpenBLAS libopenblas-dev)
cdsp_require(METIS libmetis-dev)
cdsp_require(CHOLMOD libsuitesparse-dev)
cdsp_require(OSMesa libosmesa6-dev)
cdsp_require(PNG libpng-dev)
cdsp_require(nlohmann_json nlohmann-json3-dev 3)

# CHOLMOD's dense kernels must run on OpenBLAS, but Debian's libceres links
# ATLAS's libf77blas, whose dgemm_ would win the symbol lookup. cdsp::blas
# puts libopenblas on the link line ahead of everything else and keeps it
# there even under --as-needed (no cdsp symbol references it directly).
if(NOT TARGET cdsp_blas)
  add_library(cdsp_blas INTERFACE)
  add_library(cdsp::blas ALIAS cdsp_blas)
  target_link_libraries(cdsp_blas INTERFACE
    "-Wl,--push-state,--no-as-needed" OpenBLAS::OpenBLAS "-Wl,--pop-state")
  install(TARGETS cdsp_blas EXPORT cdspTargets)
endif()
