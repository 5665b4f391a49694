# One test executable per library folder; every *_test.cc of tests/<folder>/ belongs to it.
function(quadcert_test_folder folder)
  file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT _srcs)
    return()
  endif()
  set(_exe ${folder}_tests)
  add_executable(${_exe} ${_srcs})
  target_link_libraries(${_exe} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${_exe} PRIVATE
    QUADCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    QUADCERT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  quadcert_warnings(${_exe})
  gtest_discover_tests(${_exe} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

quadcert_test_folder(common quadcert_common)
quadcert_test_folder(model quadcert_model)
quadcert_test_folder(controllers quadcert_controllers)
if(TARGET quadcert_proofs_numeric)
  quadcert_test_folder(proofs_numeric quadcert_proofs_numeric)
endif()
quadcert_test_folder(analysis quadcert_analysis)
quadcert_test_folder(configs quadcert_config)
# some reports tests make their input with a study (the section of a real run)
quadcert_test_folder(reports quadcert_reports quadcert_studies)
quadcert_test_folder(studies quadcert_studies)
quadcert_test_folder(apps quadcert_app)
# A library that starts threads before main() with SIGINT/SIGTERM unblocked, as OpenBLAS's pthread
# build does; the interrupt tests run quadcert under LD_PRELOAD of it (tests/apps/thread_before_main.cc).
find_package(Threads REQUIRED)
add_library(qc_thread_before_main SHARED ${CMAKE_CURRENT_SOURCE_DIR}/apps/thread_before_main.cc)
target_link_libraries(qc_thread_before_main PRIVATE Threads::Threads)
if(TARGET apps_tests)
  add_dependencies(apps_tests qc_thread_before_main)
  target_compile_definitions(apps_tests PRIVATE QUADCERT_THREAD_BEFORE_MAIN_LIB="$<TARGET_FILE:qc_thread_before_main>")
endif()

# cmake --install + find_package(quadcert) from a downstream project.
add_test(NAME install.find_package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)

# The report in a real headless browser (issue 4): `quadcert reproduce` writes a run directory
# (fixture), then scripts/browser_test.sh opens its index.html in Debian's Chromium and saves
# browser/report.png in the build tree (the test artifact).
add_test(NAME reports.reproduce_run
         COMMAND quadcert reproduce --out ${PROJECT_BINARY_DIR}/browser/run --jobs 2 --configs configs
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# ~45 s in Release; under the sanitizers (scripts/sanitize.sh) the certificates, worst case,
# margins and region of attraction take several minutes
set_tests_properties(reports.reproduce_run PROPERTIES FIXTURES_SETUP report_run TIMEOUT 1200 PROCESSORS 2)
add_test(NAME reports.browser
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/browser_test.sh ${PROJECT_BINARY_DIR}/browser/run
                 ${PROJECT_BINARY_DIR}/browser/report.png)
set_tests_properties(reports.browser PROPERTIES FIXTURES_REQUIRED report_run TIMEOUT 180)
# The same for the report of another command (issue 9: the report for every run): a small margins
# run with motors, opened in Chromium (scan plots, projections of the attainable moment set).
add_test(NAME reports.margins_run
         COMMAND bash ${PROJECT_SOURCE_DIR}/reports/web/test/margins_run.sh $<TARGET_FILE:quadcert> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/browser_margins)
set_tests_properties(reports.margins_run PROPERTIES FIXTURES_SETUP margins_run TIMEOUT 120 PROCESSORS 2)
add_test(NAME reports.browser_margins
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/browser_test.sh ${PROJECT_BINARY_DIR}/browser_margins/run
                 ${PROJECT_BINARY_DIR}/browser_margins/report.png)
set_tests_properties(reports.browser_margins PROPERTIES FIXTURES_REQUIRED margins_run TIMEOUT 180)
# The same for a sweep's report (issue 16), from a hand-written fixture: line plots with the
# timed-out point marked, the tables (reports/web/test/sweep_run.sh).
add_test(NAME reports.sweep_run
         COMMAND bash ${PROJECT_SOURCE_DIR}/reports/web/test/sweep_run.sh $<TARGET_FILE:quadcert> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/browser_sweep)
set_tests_properties(reports.sweep_run PROPERTIES FIXTURES_SETUP sweep_run TIMEOUT 60)
add_test(NAME reports.browser_sweep
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/browser_test.sh ${PROJECT_BINARY_DIR}/browser_sweep/run
                 ${PROJECT_BINARY_DIR}/browser_sweep/report.png)
set_tests_properties(reports.browser_sweep PROPERTIES FIXTURES_REQUIRED sweep_run TIMEOUT 180)
