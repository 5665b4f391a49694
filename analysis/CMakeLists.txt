# analysis: run metrics, worst-case disturbance search (Ipopt), margins, sweeps.
quadcert_library(NAME quadcert_analysis DEPS quadcert_controllers PRIVATE_DEPS PkgConfig::IPOPT quadcert_proofs_numeric)
