# The Python module `myospace` (docs/python.md): the package directory
# build/python/myospace/ holds __init__.py, _errors.py and the compiled _myospace, so
#   PYTHONPATH=build/python python3 -c "import myospace"
# works from the build tree. pybind11 (Debian's pybind11-dev) is found at the top level.
set(myospace_python_dir ${PROJECT_BINARY_DIR}/python/myospace)
# NO_EXTRAS: no LTO and no strip (the static libraries are not LTO objects; keep symbols)
pybind11_add_module(myospace_python MODULE NO_EXTRAS myospace_python.cpp)
set_target_properties(myospace_python PROPERTIES
  OUTPUT_NAME _myospace
  LIBRARY_OUTPUT_DIRECTORY ${myospace_python_dir})
target_link_libraries(myospace_python PRIVATE myospace::myospace myospace_warnings)

configure_file(myospace/__init__.py ${myospace_python_dir}/__init__.py @ONLY)
configure_file(myospace/_errors.py ${myospace_python_dir}/_errors.py COPYONLY)

# `cmake --install` puts the package where Debian's python3 looks for a prefix's modules
# (/usr/local/lib/python3.11/dist-packages for the default prefix); another place with
# -DMYOSPACE_PYTHON_INSTALL_DIR=... (relative to the prefix, or absolute).
set(MYOSPACE_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python package myospace")
install(TARGETS myospace_python LIBRARY DESTINATION ${MYOSPACE_PYTHON_INSTALL_DIR}/myospace COMPONENT python)
install(FILES ${myospace_python_dir}/__init__.py ${myospace_python_dir}/_errors.py
        DESTINATION ${MYOSPACE_PYTHON_INSTALL_DIR}/myospace COMPONENT python)
