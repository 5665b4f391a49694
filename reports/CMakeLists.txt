# reports: atomic output, CSV/JSON/JUnit writers, the self-contained HTML report.
set(_reports_deps quadcert_config quadcert_analysis nlohmann_json::nlohmann_json)
if(TARGET quadcert_proofs_numeric)
  list(APPEND _reports_deps quadcert_proofs_numeric)
endif()
quadcert_library(NAME quadcert_reports DEPS ${_reports_deps} PRIVATE_DEPS fmt::fmt)
include(${CMAKE_CURRENT_SOURCE_DIR}/web/web_assets.cmake)  # the HTML report front-end (issue 4)
