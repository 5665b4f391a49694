# A downstream project: finds the installed quadcert package and links its libraries.
cmake_minimum_required(VERSION 3.25)
project(quadcert_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(quadcert REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE quadcert::quadcert_controllers)
