# reports: formats/ (atomic output, CSV/JSON/JUnit writers, the run manifest) and html/ (the
# self-contained HTML report and its sections). It formats results; it runs nothing.
set(_reports_deps quadcert_config quadcert_analysis nlohmann_json::nlohmann_json)
if(TARGET quadcert_proofs_numeric)
  list(APPEND _reports_deps quadcert_proofs_numeric)
endif()
quadcert_library(NAME quadcert_reports DEPS ${_reports_deps} SUBDIRS formats html PRIVATE_DEPS fmt::fmt)
include(${CMAKE_CURRENT_SOURCE_DIR}/web/web_assets.cmake)  # the HTML report front-end

# The build's provenance in every output: version and `git rev-parse --short HEAD` at
# configure time ("unknown" outside a git tree), into a header of the build tree that only
# reports/formats/build_info.cc includes (no installed header depends on it).
set(QUADCERT_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _rev_rc ERROR_QUIET)
  if(_rev_rc EQUAL 0 AND _rev)
    set(QUADCERT_GIT_REVISION "${_rev}")
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/quadcert_build_info.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/quadcert_build_info.h @ONLY)
target_include_directories(quadcert_reports PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
