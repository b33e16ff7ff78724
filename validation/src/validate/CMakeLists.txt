# Validation: case files, computations against published data and reference simulators,
# the HTML report. myospace_sim first: it puts the static SUNDIALS archives ahead of
# Simbody on link lines (DESIGN.md link rule).
myospace_module(validate
  SOURCES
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
    self_motion.cpp
    arm26_model.cpp
    svg_plot.cpp
    html_report.cpp
    suite.cpp
  DEPS myospace_sim myospace_convert myospace_control)
