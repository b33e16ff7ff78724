# Skeleton tests. One myospace_test() per test program; keep this a simple list.
myospace_test(skeleton_test SOURCES skeleton_test.cpp DEPS myospace_skeleton)
# The scapulothoracic mobilizer: differences, energy, OpenSim's Ellipsoid-Pin-Weld chain.
myospace_test(test_scapulothoracic SOURCES scapulothoracic_test.cpp DEPS myospace_skeleton)

# CVODE and Simbody in one binary. The link rule of docs/architecture.md: Simbody's libSimTKmath
# exports an old copy of SUNDIALS' C API under the same names, so the static CVODE comes
# first and no static library's symbols are re-exported from the executable.
myospace_test(cvode_simbody_link_test SOURCES cvode_simbody_link_test.cpp
              DEPS SUNDIALS::cvode_static myospace_skeleton)
target_link_options(cvode_simbody_link_test PRIVATE "LINKER:--exclude-libs,ALL")

# Muscle paths, the muscle Jacobian and muscle torques (helpers: path test models, an
# allocation counter; arm26 from ../shared/ CSVs comes from validation/src/validate/arm26_model.h, the
# builder the validation suite uses; myospace_validate brings myospace_sim's link order).
myospace_test(test_muscle_path SOURCES muscle_path_test.cpp path_test_models.cpp
              ../support/allocation_counter.cpp DEPS myospace_validate myospace_skeleton)
myospace_test(test_muscle_torques SOURCES muscle_torques_test.cpp path_test_models.cpp
              ../support/allocation_counter.cpp DEPS myospace_validate myospace_skeleton)

# Wrap surface geometry: closed forms per kind and OpenSim 4.6 single-segment references
# (validation/reference/opensim46_wrap_*.csv). One source file per surface kind.
myospace_test(test_wrap_geometry SOURCES wrap_cylinder_test.cpp wrap_sphere_test.cpp
              wrap_ellipsoid_test.cpp wrap_torus_test.cpp DEPS myospace_skeleton)

# Wrapped muscle paths: the wrap loop, closed forms, the Jacobian against differences.
myospace_test(test_muscle_wrap SOURCES muscle_wrap_test.cpp ../support/allocation_counter.cpp
              DEPS myospace_validate myospace_skeleton)

# Massless bodies: dynamics against lumped chains and closed forms, singular mass matrices
# refused at construction and diagnosed in simulation (myospace_sim first: link order).
myospace_test(test_massless_bodies SOURCES massless_body_test.cpp DEPS myospace_sim myospace_io)

# Passive force elements (closed forms, OpenSim 4.6's BouncingBlock forces at sampled states)
# and the point-on-line and constant-distance constraints in forward runs.
myospace_test(test_passive_forces SOURCES passive_forces_test.cpp DEPS myospace_sim myospace_convert myospace_io)
