# libFuzzer targets (MYOSPACE_FUZZ=ON, clang only; tools/fuzz.sh builds and runs them).
# Every library is compiled with -fsanitize=fuzzer-no-link,address,undefined by the
# top-level CMakeLists when the option is on; the targets link libFuzzer's main.
foreach(target model_xml scenario_xml osim simm table)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE myospace_convert myospace_io myospace_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
