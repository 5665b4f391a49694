# model: plant (7)-(9), saturation, disturbances, references, integrators.
quadcert_library(NAME quadcert_model DEPS quadcert_common Eigen3::Eigen Boost::headers)
