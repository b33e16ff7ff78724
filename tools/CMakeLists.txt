add_executable(myospace_cli myospace_main.cpp inspect_command.cpp model_loading.cpp run_command.cpp convert_command.cpp validate_command.cpp output_guard.cpp
               view_command.cpp interactive_command.cpp)
set_target_properties(myospace_cli PROPERTIES OUTPUT_NAME myospace)
target_include_directories(myospace_cli PRIVATE ${PROJECT_SOURCE_DIR})
# myospace_sim first and alone: it puts the static SUNDIALS archives ahead of SimTK (docs/architecture.md)
target_link_libraries(myospace_cli PRIVATE myospace_sim myospace_validate myospace_view myospace_convert CLI11::CLI11 myospace_warnings)
