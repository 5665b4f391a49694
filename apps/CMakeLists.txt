# apps: the parameter-file loader (quadcert_config) and the `quadcert` command.
add_library(quadcert_config config.cc yaml_reader.cc config.h yaml_reader.h)
add_library(quadcert::quadcert_config ALIAS quadcert_config)
target_include_directories(quadcert_config PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/quadcert>)
find_package(OpenSSL REQUIRED)
target_link_libraries(quadcert_config PUBLIC quadcert_analysis yaml-cpp PRIVATE OpenSSL::Crypto)
quadcert_warnings(quadcert_config)
install(TARGETS quadcert_config EXPORT quadcertTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES config.h yaml_reader.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadcert/apps)

file(GLOB _cmd_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(quadcert main.cc ${_cmd_srcs})
target_link_libraries(quadcert PRIVATE quadcert_config quadcert_reports CLI11::CLI11 fmt::fmt)
quadcert_warnings(quadcert)
install(TARGETS quadcert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
