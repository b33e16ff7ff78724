# The sweep module (reader, designs, paths, runs) and the sweep command end to end
# (--jobs, mpirun, shards and merge, resume after a kill, failed runs, bad files).
myospace_test(test_sweep SOURCES sweep_test.cpp DEPS myospace_sim myospace_sweep myospace_io)
add_test(NAME sweep_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh $<TARGET_FILE:myospace_cli> ${MYOSPACE_SOURCE_ROOT})
