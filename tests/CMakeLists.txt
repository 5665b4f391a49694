# One test executable per library folder; every *_test.cc of tests/<folder>/ belongs to it.
function(quadcert_test_folder folder)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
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

quadcert_test_folder(model quadcert_model)
quadcert_test_folder(controllers quadcert_controllers)
if(TARGET quadcert_proofs_numeric)
  quadcert_test_folder(proofs_numeric quadcert_proofs_numeric)
endif()
quadcert_test_folder(analysis quadcert_analysis)
quadcert_test_folder(reports quadcert_reports)
quadcert_test_folder(apps quadcert_app)

# cmake --install + find_package(quadcert) from a downstream project.
add_test(NAME install.find_package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
