# analysis: run metrics, worst-case disturbance search (Ipopt), margins, sweeps, region of attraction.
# CGAL (roa_geometry.cc, attainable_moments.cc) and SuiteSparse (cell_map.cc) are part of the
# README's setup: required. CGAL is header-only: a build-time dependency; what its exact predicates
# need at link time (GMP, MPFR) is linked by name, so the installed package needs no CGAL CMake files.
if(NOT TARGET CGAL::CGAL)
  message(FATAL_ERROR "CGAL not found (Debian: libcgal-dev); analysis/roa_geometry.cc needs it")
endif()
if(NOT TARGET SuiteSparse::cxsparse OR NOT TARGET SuiteSparse::umfpack)
  message(FATAL_ERROR "SuiteSparse not found (Debian: libsuitesparse-dev); analysis/cell_map.cc needs it")
endif()
# MPI (sweep_mpi.cc) is linked before Ipopt: Ipopt's sequential MUMPS exports dummy MPI symbols
# (docs: ../shared/spec/DEPENDENCIES.md), and the real libmpi must be found first.
set(_mpi_dep "")
if(MPI_CXX_FOUND)
  set(_mpi_dep MPI::MPI_CXX)
endif()
# liblzma (ulog_events.cc: the xz-compressed event definitions in PX4 logs; Debian: liblzma-dev).
# Linked by name outside the build tree, like gmp/mpfr: the installed package needs no FindLibLZMA.
find_package(LibLZMA REQUIRED)
quadcert_library(NAME quadcert_analysis DEPS quadcert_controllers quadcert_proofs_numeric
                 PRIVATE_DEPS ${_mpi_dep} PkgConfig::IPOPT $<BUILD_INTERFACE:CGAL::CGAL> gmp mpfr
                              SuiteSparse::cxsparse SuiteSparse::umfpack
                              $<BUILD_INTERFACE:LibLZMA::LibLZMA> $<INSTALL_INTERFACE:lzma>
                              nlohmann_json::nlohmann_json)
target_compile_definitions(quadcert_analysis PRIVATE QUADCERT_HAVE_MPI=$<BOOL:${MPI_CXX_FOUND}>)
