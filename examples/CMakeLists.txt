# Short programs that embed the library through its public headers. The tests run them.
#
# This directory is also a project of its own, a consumer of the installed package
# (docs/cpp-api.md; the test package_consumer builds it so):
#   cmake --install build --prefix /opt/myospace
#   cmake -S examples -B build-examples -G Ninja -DCMAKE_PREFIX_PATH=/opt/myospace
#   cmake --build build-examples && build-examples/example_embed_simulation
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(myospace_examples LANGUAGES CXX)
  find_package(myospace 0.1 CONFIG REQUIRED)
  # the data/ the example reads by default: the repository this directory is in
  get_filename_component(MYOSPACE_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
  set(example_warnings "")
else()
  set(example_warnings myospace_warnings)
endif()

add_executable(example_embed_simulation embed_simulation.cpp)
target_compile_definitions(example_embed_simulation PRIVATE MYOSPACE_SOURCE_ROOT="${MYOSPACE_SOURCE_ROOT}")
# myospace::myospace: every module in link order, with the SUNDIALS link rule (docs/architecture.md)
target_link_libraries(example_embed_simulation PRIVATE myospace::myospace ${example_warnings})
if(BUILD_TESTING AND NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  add_test(NAME example_embed_simulation COMMAND example_embed_simulation)
endif()
