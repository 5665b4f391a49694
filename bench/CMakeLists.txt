# Google Benchmark programs (results recorded in docs/PERFORMANCE.md).
file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(_src IN LISTS _bench)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE quadcert_analysis benchmark::benchmark)
  quadcert_warnings(${_name})
endforeach()
