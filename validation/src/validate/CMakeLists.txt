# Validation: case files, computations against published data and reference simulators,
# the HTML report. Not part of the engine (lib/): a library of its own that only the
# command line (myospace validate) and the tests link; the installed package does not
# hold it (docs/architecture.md). myospace_sim first: it puts the static SUNDIALS archives
# ahead of Simbody on link lines (the link rule, docs/architecture.md).
add_library(myospace_validate STATIC
  reference_table.cpp
  validation_case.cpp
  metric.cpp
  computations.cpp
  muscle_computations.cpp
  skeleton_computations.cpp
  simulation_computations.cpp
  control_computations.cpp
  posture_computations.cpp
  task_response_computations.cpp
  whole_body_computations.cpp
  self_motion.cpp
  arm26_model.cpp
  svg_plot.cpp
  html_report.cpp
  suite.cpp)
# "validate/..." includes resolve from validation/src; the engine's from lib/ (through the
# modules it links)
target_include_directories(myospace_validate PUBLIC ${PROJECT_SOURCE_DIR}/validation/src)
target_link_libraries(myospace_validate PUBLIC myospace_sim myospace_view myospace_convert myospace_control
                      PRIVATE myospace_warnings)
