# The viewer (lib/view): scenes and frames against the skeleton, the page's JSON and
# WebSocket pieces (SHA-1 and the handshake against RFC 3174 / RFC 6455 examples), the
# message parser, the stepped simulation with live goal changes; the built `myospace
# view` page in headless chromium; `myospace interactive` against a WebSocket client.
myospace_test(test_view SOURCES view_test.cpp DEPS myospace_view)

myospace_test(test_view_command SOURCES view_command_test.cpp ../validate/png_check.cpp DEPS myospace_view)
add_dependencies(test_view_command myospace_cli)
target_compile_definitions(test_view_command PRIVATE MYOSPACE_CLI="$<TARGET_FILE:myospace_cli>")
target_include_directories(test_view_command PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../validate)
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_link_libraries(test_view_command PRIVATE ZLIB::ZLIB)
  target_compile_definitions(test_view_command PRIVATE MYOSPACE_HAVE_ZLIB)
endif()

find_package(Python3 QUIET COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME view_interactive
           COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/interactive_test.py
                   $<TARGET_FILE:myospace_cli> ${MYOSPACE_SOURCE_ROOT})
  set_tests_properties(view_interactive PROPERTIES TIMEOUT 300)
endif()
