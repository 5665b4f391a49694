# reports: atomic output, CSV/JSON/JUnit writers, the self-contained HTML report.
quadcert_library(NAME quadcert_reports DEPS quadcert_analysis nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
