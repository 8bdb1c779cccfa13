# The Python module `cdsp` (pybind11, numpy), built next to the library:
# build/python/cdsp*.so, importable with PYTHONPATH=build/python
# (docs/python.md). Its pytest suite runs under ctest.

# Debian's interpreter, the one with Debian's numpy and pytest.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 and Python's headers "
    "(Debian packages pybind11-dev python3-dev). Run scripts/setup.sh, or "
    "configure with -DCDSP_BUILD_PYTHON=OFF.")
endif()

pybind11_add_module(cdsp_python cdsp_module.cc)
# Its dependencies are Debian's shared libraries: no RPATH to rewrite when
# it is installed.
set_target_properties(cdsp_python PROPERTIES
  OUTPUT_NAME cdsp LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  BUILD_WITH_INSTALL_RPATH ON)
target_link_libraries(cdsp_python PRIVATE
  cdsp::blas cdsp::cgal cdsp::io cdsp::render cdsp::solver cdsp::web cdsp_warnings)

if(CDSP_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(environment
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "CDSP_CGAL_MESH_DIR=${CDSP_CGAL_MESH_DIR}"
    ${CDSP_TEST_ENVIRONMENT})
  if(CDSP_BUILD_EXAMPLES)
    # The programs the tests compare with.
    list(APPEND environment "CDSP_EDIT=$<TARGET_FILE:cdsp_edit>"
         "CDSP_CURVATURE=$<TARGET_FILE:cdsp_curvature>")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${environment}")
endif()

# cmake --install puts the module where Debian's python3 finds it for the
# prefix: /usr/local/lib/python3.X/dist-packages for the default prefix.
set(CDSP_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the Python module is installed, under the prefix")
install(TARGETS cdsp_python LIBRARY DESTINATION ${CDSP_PYTHON_INSTALL_DIR})
