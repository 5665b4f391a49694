# studies: one workflow per command, the only layer that runs whole commands — simulate, certify
# (the certificate assembled in one place: theorems, margins, reach rows), worst_case, margins, roa,
# reach, tune (with its simulated stage), sweep, log, reproduce; the paper's claims and Fig. 3
# under paper/. Each takes a parsed config (configs/) and returns a result that reports/ formats;
# apps/ and python/ call only this layer for whole commands.
quadcert_library(NAME quadcert_studies DEPS quadcert_reports quadcert_config quadcert_analysis
                 quadcert_proofs_numeric SUBDIRS paper PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
# studies/paper/data_dirs.cc: a binary run from the build tree falls back to the source tree's configs
target_compile_definitions(quadcert_studies PRIVATE QUADCERT_SOURCE_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
