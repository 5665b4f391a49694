# apps: the parameter-file loader (quadcert_config), the subcommands (quadcert_app: every other
# apps/*.cc but main.cc) and the `quadcert` command.
find_package(OpenSSL REQUIRED)
add_library(quadcert_config config.cc yaml_reader.cc config.h yaml_reader.h)
add_library(quadcert::quadcert_config ALIAS quadcert_config)
target_include_directories(quadcert_config PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/quadcert>)
target_link_libraries(quadcert_config PUBLIC quadcert_analysis yaml-cpp PRIVATE OpenSSL::Crypto)
quadcert_warnings(quadcert_config)
install(TARGETS quadcert_config EXPORT quadcertTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES config.h yaml_reader.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadcert/apps)

file(GLOB _app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM _app_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cc ${CMAKE_CURRENT_SOURCE_DIR}/config.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/yaml_reader.cc)
add_library(quadcert_app STATIC ${_app_srcs})
target_link_libraries(quadcert_app PUBLIC quadcert_config quadcert_reports CLI11::CLI11 fmt::fmt)
if(TARGET quadcert_proofs_numeric)
  target_link_libraries(quadcert_app PUBLIC quadcert_proofs_numeric)
endif()
quadcert_warnings(quadcert_app)

add_executable(quadcert main.cc)
target_link_libraries(quadcert PRIVATE quadcert_app)
quadcert_warnings(quadcert)
install(TARGETS quadcert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
