# apps: the `quadcert` command — command-line mapping only (quadcert_app: every apps/*.cc but
# main.cc, each cmd_*.cc a thin adapter from flags to library calls and printing).
file(GLOB _app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM _app_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(quadcert_app STATIC ${_app_srcs})
target_link_libraries(quadcert_app PUBLIC quadcert_studies quadcert_config quadcert_reports quadcert_proofs_numeric CLI11::CLI11 fmt::fmt)
quadcert_warnings(quadcert_app)

add_executable(quadcert main.cc)
target_link_libraries(quadcert PRIVATE quadcert_app)
quadcert_warnings(quadcert)
install(TARGETS quadcert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
