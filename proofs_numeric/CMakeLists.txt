# proofs_numeric: numeric checks of Theorems 1-2 and Lemmas 1-5 (MODEL.md §8).
file(GLOB _pn CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(_pn)
  quadcert_library(NAME quadcert_proofs_numeric DEPS quadcert_controllers PRIVATE_DEPS PkgConfig::IPOPT fmt::fmt)
endif()
