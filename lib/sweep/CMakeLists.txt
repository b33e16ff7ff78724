# Parameter sweeps and Monte Carlo studies (docs/sweep-format.md): the sweep file, the
# designs, runs applied in memory to the base model and scenario, the results directory
# and its report. myospace_sim first (DESIGN.md link rule); the report draws with the
# validate module's SVG plots.
myospace_module(sweep
  SOURCES sweep_xml.cpp design.cpp runner.cpp results.cpp
  DEPS myospace_sim myospace_validate myospace_io)
