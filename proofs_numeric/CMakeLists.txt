# proofs_numeric: numeric checks of Theorems 1-2 and Lemmas 1-5 (MODEL.md §8).
file(GLOB _pn CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
find_package(Threads REQUIRED)  # theorem1_proof.cc proves the channels on their own threads
if(_pn)
  quadcert_library(NAME quadcert_proofs_numeric DEPS quadcert_controllers PRIVATE_DEPS PkgConfig::IPOPT fmt::fmt
                   Threads::Threads)
endif()
# interval.cc is the only file that includes CGAL (header-only CGAL/Interval_nt.h, in /usr/include):
# its directed rounding needs -frounding-math so that GCC does not fold or reorder FP operations
# across the rounding-mode switches (docs/proofs/prover.md).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/interval.cc PROPERTIES COMPILE_OPTIONS -frounding-math)
