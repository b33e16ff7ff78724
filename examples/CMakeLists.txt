# Short programs that embed the library through its public headers. The tests run them.
add_executable(example_embed_simulation embed_simulation.cpp)
target_compile_definitions(example_embed_simulation PRIVATE MYOSPACE_SOURCE_ROOT="${MYOSPACE_SOURCE_ROOT}")
# myospace_sim first: it puts the static SUNDIALS archives ahead of SimTK (DESIGN.md)
target_link_libraries(example_embed_simulation PRIVATE myospace_sim myospace_io myospace_warnings)
if(BUILD_TESTING)
  add_test(NAME example_embed_simulation COMMAND example_embed_simulation)
endif()
