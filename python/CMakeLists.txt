# python: the `quadcert` Python module — pybind11 bindings of the library calls
# (module.cc → quadcert/_quadcert*.so) plus the pure-Python package quadcert/ (exceptions,
# result classes). Built for Debian's /usr/bin/python3 (a pyenv shim on PATH would pick another
# interpreter and NumPy; docs: /work/shared/spec/DEPENDENCIES.md).
set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/quadcert)

pybind11_add_module(_quadcert module.cc analysis_bindings.cc ulog_bindings.cc)
target_link_libraries(_quadcert PRIVATE quadcert_studies quadcert_reports quadcert_config quadcert_analysis quadcert_proofs_numeric)
quadcert_warnings(_quadcert)
set_target_properties(_quadcert PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg})

# The static libraries linked into the shared module must be position-independent.
set_target_properties(quadcert_common quadcert_model quadcert_controllers quadcert_proofs_numeric quadcert_analysis
                      quadcert_config quadcert_reports quadcert_studies PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python part next to the extension, so PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} imports it.
set(_py_srcs __init__.py _errors.py _ulog.py)
foreach(f ${_py_srcs})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/quadcert/${f} ${_pkg}/${f} COPYONLY)
endforeach()

# Installed into <prefix>/lib/pythonX.Y/dist-packages, which Debian's python3 searches for
# prefixes /usr/local (default) and /usr/local-like trees (site.py: lib/pythonX.Y/dist-packages).
set(QUADCERT_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the quadcert Python package (relative to the prefix)")
install(TARGETS _quadcert LIBRARY DESTINATION ${QUADCERT_PYTHON_INSTALL_DIR}/quadcert)
install(FILES quadcert/__init__.py quadcert/_errors.py quadcert/_ulog.py DESTINATION ${QUADCERT_PYTHON_INSTALL_DIR}/quadcert)

if(QUADCERT_BUILD_TESTS)
  set(_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "QUADCERT_EXE=$<TARGET_FILE:quadcert>"
           "QUADCERT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg")
  # One ctest entry per test file (python.test_<file>), so that ctest -j spreads them over the
  # cores beside the C++ tests (one pytest session of all files held both cores for 3.5 min).
  # Each session has its own --basetemp. The files whose tests interrupt a run midway, or start
  # worker processes, reserve both cores, as the whole session did.
  file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_file IN LISTS _py_tests)
    get_filename_component(_name ${_file} NAME_WE)
    add_test(NAME python.${_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest_${_name} ${_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set(_processors 1)
    if(_name MATCHES "^test_(threads_and_interrupts|worst_case|reproduce)$")
      set(_processors 2)
    endif()
    set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 900 PROCESSORS ${_processors})
  endforeach()
  add_test(NAME python.example_gain_sweep
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/gain_sweep.py
                   ${PROJECT_SOURCE_DIR}/configs/paper_s2.yaml ${CMAKE_CURRENT_BINARY_DIR}/gain_sweep --points 4
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example_gain_sweep PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300)
endif()

# cmake --install puts an importable package into <prefix>/${QUADCERT_PYTHON_INSTALL_DIR}.
if(QUADCERT_BUILD_TESTS)
  set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/install-test)
  add_test(NAME python.installed_module
           COMMAND bash -c "rm -rf '${_prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${_prefix}' >/dev/null && cd / && PYTHONPATH='${_prefix}/${QUADCERT_PYTHON_INSTALL_DIR}' '${Python_EXECUTABLE}' -c \"import quadcert, sys; assert quadcert.__file__.startswith('${_prefix}'), quadcert.__file__; c = quadcert.load('${_prefix}/share/quadcert/configs/paper_s2.yaml'); c.simulation.horizon = 0.5; r = quadcert.simulate(c); assert r.ok and r.t[-1] == 0.5; print('installed module:', quadcert.__file__)\"")
  set_tests_properties(python.installed_module PROPERTIES TIMEOUT 120)
endif()
