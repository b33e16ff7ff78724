# Metabolics probes: closed-form terms, native XML, the .osim ProbeSet, outputs, OpenSim 4.6.
# myospace_sim first (docs/architecture.md link order: static CVODE before anything pulling Simbody).
myospace_test(test_metabolics SOURCES metabolics_test.cpp DEPS myospace_sim myospace_convert)
