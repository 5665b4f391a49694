# analysis: run metrics, worst-case disturbance search (Ipopt), margins, sweeps.
# CGAL only in attainable_moments.cc (the motor-level margin). CGAL is header-only: it is a
# build-time dependency; what its exact predicates need at link time (GMP, MPFR) is linked by name,
# so the installed package does not need CGAL's CMake files.
quadcert_library(NAME quadcert_analysis DEPS quadcert_controllers
                 PRIVATE_DEPS PkgConfig::IPOPT $<BUILD_INTERFACE:CGAL::CGAL> gmp mpfr)
