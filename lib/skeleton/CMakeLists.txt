# Simbody appears only in this module (and in what sim/ needs of its state).
myospace_module(skeleton
  SOURCES
    skeleton.cpp
    muscle_path.cpp
    wrap_geometry.cpp
    wrap_cylinder.cpp
    wrap_sphere.cpp
    wrap_ellipsoid.cpp
    wrap_torus.cpp
    muscle_torques.cpp
    skeleton_build.cpp
    passive_forces.cpp
    mass_matrix_check.cpp
    simbody_function.cpp
    spatial_transform_mobilizer.cpp
    scapulothoracic_mobilizer.cpp
  DEPS myospace_model SimTKsimbody SimTKmath SimTKcommon)
