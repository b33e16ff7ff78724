# The installed package from the outside (package_test.sh): cmake --install into a
# temporary prefix, then examples/ configured, built and run against it with
# find_package(myospace CONFIG REQUIRED).
add_test(NAME package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${MYOSPACE_SOURCE_ROOT}
                 ${CMAKE_COMMAND} ${CMAKE_GENERATOR} "${CMAKE_MAKE_PROGRAM}"
                 "$<$<BOOL:${myospace_build_python}>:${Python_EXECUTABLE}>")
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
