# quadcert_library(NAME <name> DEPS <targets...> [PRIVATE_DEPS <targets...>] [SUBDIRS <dirs...>])
# One library per top-level folder: every .cc of the folder is a source, every .h a public
# header installed under include/quadcert/<folder>/. Headers are included as "folder/name.h".
# SUBDIRS: subfolders that belong to the same library (studies/paper/: "studies/paper/name.h").
function(quadcert_library)
  cmake_parse_arguments(QL "" "NAME" "DEPS;PRIVATE_DEPS;SUBDIRS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  file(GLOB _hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  get_filename_component(_folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(_sub_hdrs_all "")
  foreach(_sub ${QL_SUBDIRS})
    file(GLOB _sub_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_sub}/*.cc)
    file(GLOB _sub_hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_sub}/*.h)
    list(APPEND _srcs ${_sub_srcs})
    list(APPEND _sub_hdrs_all ${_sub_hdrs})
    install(FILES ${_sub_hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadcert/${_folder}/${_sub})
  endforeach()
  add_library(${QL_NAME} ${_srcs} ${_hdrs} ${_sub_hdrs_all})
  add_library(quadcert::${QL_NAME} ALIAS ${QL_NAME})
  target_include_directories(${QL_NAME} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/quadcert>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${QL_NAME} PUBLIC ${QL_DEPS} PRIVATE ${QL_PRIVATE_DEPS})
  quadcert_warnings(${QL_NAME})
  install(TARGETS ${QL_NAME} EXPORT quadcertTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${_hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadcert/${_folder})
endfunction()

# Warnings on quadcert's own code only; third-party headers come in as system includes.
function(quadcert_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+ at -O2
  # (GCC bug 105329); they are not in quadcert's code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(QUADCERT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
