# analysis: run metrics, worst-case disturbance search (Ipopt), margins, sweeps.
# CGAL only in attainable_moments.cc (the motor-level margin).
quadcert_library(NAME quadcert_analysis DEPS quadcert_controllers PRIVATE_DEPS PkgConfig::IPOPT CGAL::CGAL)
