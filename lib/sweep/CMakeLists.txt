# Parameter sweeps and Monte Carlo studies (docs/sweep-format.md): the sweep file, the
# designs, runs applied in memory to the base model and scenario, the results directory
# (journals, summary.csv, sensitivities). The HTML report is drawn by the command line
# (tools/sweep_report.cpp, with the validation suite's plots). myospace_sim first (the link
# rule, docs/architecture.md).
myospace_module(sweep
  SOURCES sweep_xml.cpp design.cpp runner.cpp results.cpp
  DEPS myospace_sim myospace_io)
