# libFuzzer targets for the parameter-file loader and the ULog reader (docs/ROBUSTNESS.md,
# "Fuzzing"). Needs clang.
#
# Two ways in:
#  - standalone (what scripts/fuzz.sh does): this folder is the top-level project; it adds the
#    quadcert tree below itself with the fuzzer's coverage instrumentation plus ASan/UBSan on
#    every translation unit:
#      cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz --target config_fuzzer ulog_fuzzer
#  - from the top-level CMakeLists.txt when it adds this folder under QUADCERT_FUZZ=ON (it must
#    then add -fsanitize=fuzzer-no-link,address,undefined to every target itself).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(quadcert_fuzz LANGUAGES CXX)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "the fuzz build needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  set(QUADCERT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(QUADCERT_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  # clang warns about other things than GCC; the GCC build is the one that enforces -Werror
  set(QUADCERT_WERROR OFF CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. quadcert EXCLUDE_FROM_ALL)
elseif(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUADCERT_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

add_executable(config_fuzzer ${CMAKE_CURRENT_LIST_DIR}/config_fuzzer.cc)
target_link_libraries(config_fuzzer PRIVATE quadcert_config)
# the standard is set in the quadcert tree's scope, not in this (parent) one
target_compile_features(config_fuzzer PRIVATE cxx_std_20)
set_target_properties(config_fuzzer PROPERTIES CXX_EXTENSIONS OFF)
target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(ulog_fuzzer ${CMAKE_CURRENT_LIST_DIR}/ulog_fuzzer.cc)
target_link_libraries(ulog_fuzzer PRIVATE quadcert_analysis)
target_compile_features(ulog_fuzzer PRIVATE cxx_std_20)
set_target_properties(ulog_fuzzer PROPERTIES CXX_EXTENSIONS OFF)
target_link_options(ulog_fuzzer PRIVATE -fsanitize=fuzzer)
