# Validation suite tests: the library's parts (cases, metrics, reference files, plots),
# and the built `myospace validate` command on the whole suite, on a broken reference, and
# its report in a headless browser.
myospace_test(test_validate SOURCES metric_test.cpp reference_table_test.cpp validation_case_test.cpp
              svg_plot_test.cpp svg_text_check.cpp DEPS myospace_validate)

myospace_test(test_validate_command SOURCES validate_command_test.cpp png_check.cpp svg_text_check.cpp DEPS myospace_validate)
add_dependencies(test_validate_command myospace_cli)
target_compile_definitions(test_validate_command PRIVATE MYOSPACE_CLI="$<TARGET_FILE:myospace_cli>")
# zlib decodes the screenshot's pixels; without it the check falls back to the image data size
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_link_libraries(test_validate_command PRIVATE ZLIB::ZLIB)
  target_compile_definitions(test_validate_command PRIVATE MYOSPACE_HAVE_ZLIB)
endif()
