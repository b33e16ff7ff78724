# Converter tests. One myospace_test() per test program; keep this a simple list.
# myospace_sim first (docs/architecture.md link order: static CVODE before anything pulling Simbody).
myospace_test(test_convert_osim SOURCES osim_convert_test.cpp DEPS myospace_sim myospace_convert)
myospace_test(test_convert_scapulothoracic SOURCES osim_scapulothoracic_test.cpp
              DEPS myospace_sim myospace_convert)
myospace_test(test_convert_simm
  SOURCES simm_preprocessor_test.cpp simm_convert_test.cpp simm_bothlegs_test.cpp simm_models_test.cpp
  DEPS myospace_sim myospace_convert)

myospace_test(test_convert_roundtrip SOURCES roundtrip_test.cpp DEPS myospace_sim myospace_convert)

# Massless bodies in OpenSim models (Arnold2010's walker knees).
myospace_test(test_convert_massless SOURCES osim_massless_test.cpp DEPS myospace_sim myospace_convert)

# Forces other than muscles and point-on-line / constant-distance constraints in .osim files
# (BouncingBlock against OpenSim 4.6's forward run).
myospace_test(test_convert_osim_forces SOURCES osim_forces_test.cpp DEPS myospace_sim myospace_convert)

# OpenSim's EllipsoidJoint and the native ellipsoid joint kind (against OpenSim 4.6).
myospace_test(test_convert_ellipsoid_joint SOURCES osim_ellipsoid_joint_test.cpp DEPS myospace_sim myospace_convert)

# Schutte1993Muscle as the Schutte1993 family (Arnold2010 against OpenSim 4.6).
myospace_test(test_convert_schutte1993 SOURCES osim_schutte1993_test.cpp DEPS myospace_sim myospace_convert myospace_control)
