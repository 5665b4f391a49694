# FindSuiteSparse: Debian 12's libsuitesparse-dev (5.12) ships neither a CMake config nor a .pc.
# Headers live in /usr/include/suitesparse. Defines imported targets
#   SuiteSparse::cholmod SuiteSparse::umfpack SuiteSparse::klu SuiteSparse::cxsparse
#   SuiteSparse::config
# and SuiteSparse_FOUND.
find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h PATH_SUFFIXES suitesparse)
set(_ss_components cholmod umfpack klu cxsparse suitesparseconfig)
set(_ss_vars SuiteSparse_INCLUDE_DIR)
foreach(_c IN LISTS _ss_components)
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_c})
  list(APPEND _ss_vars SuiteSparse_${_c}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_vars})
if(SuiteSparse_FOUND)
  foreach(_c IN LISTS _ss_components)
    set(_t ${_c})
    if(_c STREQUAL "suitesparseconfig")
      set(_t config)
    endif()
    if(NOT TARGET SuiteSparse::${_t})
      add_library(SuiteSparse::${_t} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_t} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
      if(NOT _t STREQUAL "config")
        set_property(TARGET SuiteSparse::${_t} APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::config)
      endif()
    endif()
  endforeach()
endif()
mark_as_advanced(${_ss_vars})
