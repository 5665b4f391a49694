# Google Benchmark programs (results recorded in docs/PERFORMANCE.md).
file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(_src IN LISTS _bench)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE quadcert_analysis benchmark::benchmark)
  quadcert_warnings(${_name})
endforeach()
if(TARGET prover_bench AND TARGET quadcert_proofs_numeric)
  target_link_libraries(prover_bench PRIVATE quadcert_proofs_numeric)
endif()
if(TARGET roa_bench)
  target_link_libraries(roa_bench PRIVATE quadcert_config)  # roa_bench reads configs/paper_s2.yaml
endif()
if(TARGET tune_bench)
  target_link_libraries(tune_bench PRIVATE quadcert_studies)  # run_tune reads configs/paper_s*.yaml
  target_compile_definitions(tune_bench PRIVATE QUADCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(TARGET sweep_bench)
  target_link_libraries(sweep_bench PRIVATE quadcert_studies)  # run_sweep reads configs/paper_s2.yaml
  target_compile_definitions(sweep_bench PRIVATE QUADCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(TARGET ulog_bench)
  target_compile_definitions(ulog_bench PRIVATE QUADCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # reads tests/data/ulog
endif()
