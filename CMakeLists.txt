cmake_minimum_required(VERSION 3.25)
project(quadcert VERSION 0.1.0 LANGUAGES CXX)

# quadcert: certify the gains of the quadrotor attitude controller of
# Zhang, Li, Zhang, Appl. Sci. 2024, 14, 3639 (NDI + FDO + anti-saturation).
# Libraries depend one way: common <- model <- controllers <- proofs_numeric <- analysis <- configs <- reports
# <- studies <- apps/python.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADCERT_BUILD_TESTS "Build the test suite" ON)
option(QUADCERT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(QUADCERT_WERROR "Treat warnings in quadcert's own code as errors" ON)
option(QUADCERT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUADCERT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(QuadcertTarget)

# ---- third-party dependencies (Debian 12 packages; see docs/DEPENDENCIES.md) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Boost 1.74 REQUIRED)               # header-only: Boost.Odeint
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL QUIET)                        # region-of-attraction hulls (analysis)
find_package(SuiteSparse)                       # cmake/FindSuiteSparse.cmake (no config ships)
# Sweeps on a cluster (analysis/sweep_mpi.cc). Part of the README's setup; without it `sweep`
# runs on the local cores only and says so under mpirun.
# The project's only language is C++: MPI's C API is used through its CXX component, without the
# deprecated C++ bindings (MPI_CXX_SKIP_MPICXX).
set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI COMPONENTS CXX)

if(QUADCERT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(controllers)
add_subdirectory(proofs_numeric)
add_subdirectory(analysis)
add_subdirectory(configs)
add_subdirectory(reports)
add_subdirectory(studies)
add_subdirectory(apps)

if(QUADCERT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
# ---- the Python module `quadcert`: Debian's pybind11 for Debian's /usr/bin/python3 ----
# (python3 on PATH may be a pyenv shim; see docs/DEPENDENCIES.md)
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the quadcert module")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.10 CONFIG QUIET)
# Off under the sanitizers: an ASan-instrumented extension cannot be loaded by an uninstrumented
# python3 (the ASan runtime must come first), and the fuzz build has no use for it.
if(Python_FOUND AND pybind11_FOUND AND NOT QUADCERT_SANITIZE AND NOT QUADCERT_FUZZ)
  set(_qc_python_default ON)
else()
  set(_qc_python_default OFF)
endif()
option(QUADCERT_BUILD_PYTHON "Build the Python module quadcert (pybind11 + NumPy)" ${_qc_python_default})
if(QUADCERT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(QUADCERT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# ---- install + exported package: find_package(quadcert) ----
include(CMakePackageConfigHelpers)
install(EXPORT quadcertTargets NAMESPACE quadcert:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadcert)
configure_package_config_file(cmake/quadcertConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/quadcertConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadcert)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quadcertConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quadcertConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/quadcertConfigVersion.cmake
              cmake/FindSuiteSparse.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadcert)

# the documentation beside the configs (share/quadcert/configs): README and docs/ into share/doc/quadcert
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
