# Command-line tests: the built myospace on good and bad inputs (exit codes, messages,
# no half-written output).
add_test(NAME cli_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:myospace_cli> ${MYOSPACE_SOURCE_ROOT})
